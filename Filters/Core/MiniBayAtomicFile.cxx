// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayAtomicFile.h"

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace minibay
{
namespace
{
std::string Folder(const std::string& fileName)
{
  const std::string::size_type slash = fileName.find_last_of('/');
  if (slash == std::string::npos)
  {
    return ".";
  }
  return slash == 0 ? "/" : fileName.substr(0, slash);
}

/// A name beside fileName, unique in this process and among processes.
std::string TempName(const std::string& fileName)
{
  static std::atomic<unsigned> counter{ 0 };
  return fileName + ".tmp-" + std::to_string(static_cast<long>(getpid())) + "-" +
    std::to_string(counter++);
}

/// Flush a written file's data to disk.
bool Sync(const std::string& path, std::string& error)
{
  const int fd = open(path.c_str(), O_RDONLY);
  if (fd < 0)
  {
    error = std::string("cannot open the temporary file to flush it (") + std::strerror(errno) + ")";
    return false;
  }
  const bool ok = fsync(fd) == 0;
  if (!ok)
  {
    error = std::string("cannot flush the file to disk (") + std::strerror(errno) + ")";
  }
  close(fd);
  return ok;
}
}

bool CheckWritableFile(const std::string& fileName, std::string& error)
{
  const std::string dir = Folder(fileName);
  struct stat st;
  if (stat(dir.c_str(), &st) != 0 || !S_ISDIR(st.st_mode))
  {
    error = "folder '" + dir + "' does not exist";
    return false;
  }
  if (fileName.find('\0') != std::string::npos)
  {
    error = "the file name holds a NUL character";
    return false;
  }
  if (stat(fileName.c_str(), &st) == 0 && S_ISDIR(st.st_mode))
  {
    error = "is a folder, not a file";
    return false;
  }
  // The rename would replace a FIFO or a device node with a regular file.
  if (lstat(fileName.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISLNK(st.st_mode))
  {
    error = S_ISFIFO(st.st_mode) ? "is a FIFO, not a regular file"
                                 : "is a device or socket, not a regular file";
    return false;
  }
  if (access(dir.c_str(), W_OK) != 0)
  {
    error = "folder '" + dir + "' is not writable (" + std::strerror(errno) + ")";
    return false;
  }
  return true;
}

bool WriteFileAtomically(const std::string& fileName,
  const std::function<bool(const std::string& tempName, std::string& error)>& write,
  std::string& error)
{
  error.clear();
  if (!CheckWritableFile(fileName, error))
  {
    return false;
  }
  const std::string temp = TempName(fileName);
  bool ok = false;
  try
  {
    ok = write(temp, error);
  }
  catch (const std::exception& e)
  {
    ok = false;
    error = e.what();
  }
  if (ok)
  {
    ok = Sync(temp, error);
  }
  if (ok && std::rename(temp.c_str(), fileName.c_str()) != 0)
  {
    error = std::string("cannot rename the temporary file into place (") + std::strerror(errno) + ")";
    ok = false;
  }
  if (!ok)
  {
    std::remove(temp.c_str());
    if (error.empty())
    {
      error = "cannot write the file";
    }
  }
  return ok;
}

bool WriteBytesAtomically(
  const std::string& fileName, const void* data, std::size_t size, std::string& error)
{
  return WriteFileAtomically(
    fileName,
    [&](const std::string& temp, std::string& why)
    {
      errno = 0;
      std::ofstream os(temp, std::ios::binary | std::ios::trunc);
      os.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
      os.close();
      if (!os)
      {
        why = errno ? std::string("cannot write (") + std::strerror(errno) + ")"
                    : std::string("cannot write");
        return false;
      }
      return true;
    },
    error);
}
}
