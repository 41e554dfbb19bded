// SPDX-License-Identifier: BSD-3-Clause
// MiniBayInputFile: one rule for every input. A FIFO, a device and a folder
// are refused before they are opened (a FIFO never blocks), a sparse file of
// gigabytes is refused from its size without being read, a NUL in a name is
// refused, a plain file reads whole, and the files read are remembered. The
// atomic writer refuses a FIFO target and leaves it a FIFO.
#include "MiniBayTestUtilities.h"

#include <MiniBayAtomicFile.h>
#include <MiniBayInputFile.h>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

using namespace minibay_test;

namespace
{
bool Refused(const std::string& path, std::uint64_t limit, const std::string& part)
{
  std::string content, error;
  if (minibay::ReadInputFile(path, limit, content, error))
  {
    std::cerr << path << ": expected a refusal containing '" << part << "'\n";
    return false;
  }
  if (error.find(part) == std::string::npos || !content.empty())
  {
    std::cerr << path << ": expected '" << part << "' in: " << error << "\n";
    return false;
  }
  return true;
}
}

int TestMiniBayInputFile(int, char*[])
{
  // Every check fails fast: should one regress and block, SIGALRM ends the test.
  alarm(60);
  bool ok = true;
  const std::string dir = Temp("TestMiniBayInputFile");
  mkdir(dir.c_str(), 0755);

  const std::string plain = dir + "/plain.txt";
  {
    std::ofstream out(plain, std::ios::binary | std::ios::trunc);
    out << "hello\n";
  }
  std::string content, error;
  ok = minibay::ReadInputFile(plain, 100, content, error) && content == "hello\n" && ok;
  ok = minibay::IsInputFile(plain) && ok;
  ok = Refused(plain, 3, "is 6 bytes, more than the 3 bytes this reader accepts") && ok;

  const std::string fifo = dir + "/fifo";
  unlink(fifo.c_str());
  ok = mkfifo(fifo.c_str(), 0644) == 0 && ok;
  ok = Refused(fifo, minibay::GiB, "is a FIFO, not a regular file") && ok;
  ok = !minibay::IsInputFile(fifo) && ok;

  ok = Refused("/dev/zero", minibay::GiB, "is a device, not a regular file") && ok;
  ok = Refused(dir, minibay::GiB, "is a folder, not a regular file") && ok;
  ok = Refused(dir + "/missing", minibay::GiB, "no such file") && ok;
  ok = Refused(plain + std::string(1, '\0') + "x", minibay::GiB, "NUL character") && ok;

  // 3 GiB of holes: refused from the size alone (nothing is read or allocated).
  const std::string sparse = dir + "/sparse";
  const int fd = open(sparse.c_str(), O_CREAT | O_TRUNC | O_WRONLY, 0644);
  ok = fd >= 0 && ftruncate(fd, static_cast<off_t>(3 * minibay::GiB)) == 0 && ok;
  close(fd);
  ok = Refused(sparse, minibay::GiB, "is 3.0 GiB, more than the 1.0 GiB this reader accepts") && ok;
  std::uint64_t size = 0;
  ok = minibay::CheckInputFile(sparse, 4 * minibay::GiB, error, &size) && size == 3 * minibay::GiB && ok;
  unlink(sparse.c_str());

  // The writer refuses to replace a FIFO with a regular file.
  ok = !minibay::CheckWritableFile(fifo, error) && error.find("FIFO") != std::string::npos && ok;
  ok = !minibay::WriteBytesAtomically(fifo, "x", 1, error) && ok;
  struct stat st;
  ok = lstat(fifo.c_str(), &st) == 0 && S_ISFIFO(st.st_mode) && ok;
  unlink(fifo.c_str());

  // The memory limit follows ulimit -v.
  const std::uint64_t physical = minibay::MemoryLimit();
  struct rlimit saved;
  getrlimit(RLIMIT_AS, &saved);
  struct rlimit lower = saved;
  lower.rlim_cur = 6 * minibay::GiB;
  if (saved.rlim_max == RLIM_INFINITY || saved.rlim_max >= lower.rlim_cur)
  {
    setrlimit(RLIMIT_AS, &lower);
    const std::uint64_t limited = minibay::MemoryLimit();
    setrlimit(RLIMIT_AS, &saved);
    if (limited != std::min<std::uint64_t>(physical, 6 * minibay::GiB))
    {
      std::cerr << "MemoryLimit under ulimit -v 6 GiB: " << limited << "\n";
      ok = false;
    }
  }
  ok = physical > 0 && ok;
  ok = minibay::FormatBytes(300) == "300 bytes" && minibay::FormatBytes(512 * minibay::MiB) == "512 MiB" && ok;
  return ok ? 0 : 1;
}
