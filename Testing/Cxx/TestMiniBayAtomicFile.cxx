// SPDX-License-Identifier: BSD-3-Clause
// MiniBayAtomicFile: a write lands whole; a folder that is missing, not a
// folder or not writable is refused with a clear line; a failed or throwing
// write leaves neither the target nor a temporary, and an old target stays.
#include "MiniBayTestUtilities.h"

#include <MiniBayAtomicFile.h>

#include <dirent.h>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

using namespace minibay_test;

namespace
{
std::string Read(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

/// The names in a folder, "." and ".." aside.
std::vector<std::string> List(const std::string& dir)
{
  std::vector<std::string> names;
  if (DIR* d = opendir(dir.c_str()))
  {
    while (dirent* e = readdir(d))
    {
      const std::string n = e->d_name;
      if (n != "." && n != "..")
      {
        names.push_back(n);
      }
    }
    closedir(d);
  }
  return names;
}

/// An empty scratch folder.
std::string Folder(const std::string& name)
{
  const std::string dir = Temp(name);
  for (const std::string& n : List(dir))
  {
    std::remove((dir + "/" + n).c_str());
  }
  mkdir(dir.c_str(), 0755);
  chmod(dir.c_str(), 0755);
  return dir;
}

bool Has(const std::string& text, const std::string& part)
{
  if (text.find(part) == std::string::npos)
  {
    std::cerr << "expected '" << part << "' in: " << text << "\n";
    return false;
  }
  return true;
}
}

int TestMiniBayAtomicFile(int, char*[])
{
  const std::string dir = Folder("TestMiniBayAtomicFile");
  const std::string file = dir + "/out.bin";
  std::string error;

  // 1. Success: the bytes land under the name, nothing else is left.
  MINIBAY_CHECK(minibay::WriteBytesAtomically(file, "hello", 5, error));
  MINIBAY_CHECK(error.empty());
  MINIBAY_CHECK(Read(file) == "hello");
  MINIBAY_CHECK(List(dir).size() == 1);
  // ... and again over the old file; the callback got a name beside the target.
  std::string tempSeen;
  MINIBAY_CHECK(minibay::WriteFileAtomically(
    file,
    [&](const std::string& temp, std::string&)
    {
      tempSeen = temp;
      std::ofstream(temp, std::ios::binary) << "world!";
      return true;
    },
    error));
  MINIBAY_CHECK(Read(file) == "world!");
  MINIBAY_CHECK(tempSeen.rfind(file, 0) == 0 && tempSeen != file);
  MINIBAY_CHECK(List(dir).size() == 1);

  // 2. A failing write: error text kept, old file intact, no temporary left.
  MINIBAY_CHECK(!minibay::WriteFileAtomically(
    file,
    [](const std::string& temp, std::string& why)
    {
      std::ofstream(temp, std::ios::binary) << "half";
      why = "disk full";
      return false;
    },
    error));
  MINIBAY_CHECK(error == "disk full");
  MINIBAY_CHECK(Read(file) == "world!");
  MINIBAY_CHECK(List(dir).size() == 1);

  // 3. A throwing write: the exception's text, nothing new left.
  const std::string fresh = dir + "/fresh.bin";
  MINIBAY_CHECK(!minibay::WriteFileAtomically(
    fresh,
    [](const std::string& temp, std::string&) -> bool
    {
      std::ofstream(temp, std::ios::binary) << "partial";
      throw std::runtime_error("grid too large");
    },
    error));
  MINIBAY_CHECK(error == "grid too large");
  MINIBAY_CHECK(!FileExists(fresh));
  MINIBAY_CHECK(List(dir).size() == 1);
  // A write that reports nothing still gets a message.
  MINIBAY_CHECK(!minibay::WriteFileAtomically(
    fresh, [](const std::string&, std::string&) { return false; }, error));
  MINIBAY_CHECK(!error.empty());
  MINIBAY_CHECK(List(dir).size() == 1);

  // 4. Folders that cannot take the file: missing, a file, the target a folder.
  MINIBAY_CHECK(!minibay::WriteBytesAtomically(dir + "/missing/out.bin", "x", 1, error));
  MINIBAY_CHECK(Has(error, "folder '" + dir + "/missing' does not exist"));
  MINIBAY_CHECK(!minibay::WriteBytesAtomically(file + "/out.bin", "x", 1, error));
  MINIBAY_CHECK(Has(error, "does not exist"));
  MINIBAY_CHECK(!minibay::WriteBytesAtomically(dir, "x", 1, error));
  MINIBAY_CHECK(Has(error, "is a folder"));
  MINIBAY_CHECK(!minibay::CheckWritableFile(dir, error));
  MINIBAY_CHECK(minibay::CheckWritableFile(file, error));

  // 5. A read-only folder (meaningless for a user who may write anywhere).
  const std::string locked = Folder("TestMiniBayAtomicFileLocked");
  chmod(locked.c_str(), 0555);
  if (access(locked.c_str(), W_OK) != 0)
  {
    MINIBAY_CHECK(!minibay::WriteBytesAtomically(locked + "/out.bin", "x", 1, error));
    MINIBAY_CHECK(Has(error, "folder '" + locked + "' is not writable ("));
    MINIBAY_CHECK(List(locked).empty());
  }
  else
  {
    std::cerr << "running with write access everywhere: read-only folder case skipped\n";
  }
  chmod(locked.c_str(), 0755);

  // 6. A relative name resolves against the working folder.
  MINIBAY_CHECK(chdir(dir.c_str()) == 0);
  MINIBAY_CHECK(minibay::WriteBytesAtomically("relative.bin", "ok", 2, error));
  MINIBAY_CHECK(Read(dir + "/relative.bin") == "ok");
  MINIBAY_CHECK(List(dir).size() == 2);
  return EXIT_SUCCESS;
}
