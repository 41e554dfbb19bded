// SPDX-License-Identifier: BSD-3-Clause
#include "MiniBayInputFile.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <set>
#include <utility>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

namespace minibay
{
namespace
{
using FileId = std::pair<dev_t, ino_t>;

std::mutex& InputsMutex()
{
  static std::mutex m;
  return m;
}

std::set<FileId>& Inputs()
{
  static std::set<FileId> inputs;
  return inputs;
}

void Remember(const struct stat& st)
{
  std::lock_guard<std::mutex> lock(InputsMutex());
  Inputs().insert({ st.st_dev, st.st_ino });
}

const char* Kind(mode_t mode)
{
  if (S_ISDIR(mode))
  {
    return "a folder";
  }
  if (S_ISFIFO(mode))
  {
    return "a FIFO";
  }
  if (S_ISCHR(mode) || S_ISBLK(mode))
  {
    return "a device";
  }
  if (S_ISSOCK(mode))
  {
    return "a socket";
  }
  return "not a plain file";
}

/// The checks on a stat result: regular, within the limit.
bool CheckStat(const struct stat& st, std::uint64_t maxBytes, std::string& error)
{
  if (!S_ISREG(st.st_mode))
  {
    error = std::string("is ") + Kind(st.st_mode) + ", not a regular file";
    return false;
  }
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > maxBytes)
  {
    error = "is " + FormatBytes(size) + ", more than the " + FormatBytes(maxBytes) + " this reader accepts";
    return false;
  }
  return true;
}
}

std::string FormatBytes(std::uint64_t bytes)
{
  char buf[64];
  if (bytes >= GiB)
  {
    std::snprintf(buf, sizeof(buf), "%.1f GiB", static_cast<double>(bytes) / GiB);
  }
  else if (bytes >= MiB)
  {
    std::snprintf(buf, sizeof(buf), "%.0f MiB", static_cast<double>(bytes) / MiB);
  }
  else
  {
    std::snprintf(buf, sizeof(buf), "%llu bytes", static_cast<unsigned long long>(bytes));
  }
  return buf;
}

bool CheckInputFile(
  const std::string& path, std::uint64_t maxBytes, std::string& error, std::uint64_t* size)
{
  if (path.find('\0') != std::string::npos)
  {
    error = "the file name holds a NUL character";
    return false;
  }
  if (path.empty())
  {
    error = "no file name given";
    return false;
  }
  struct stat st;
  if (stat(path.c_str(), &st) != 0)
  {
    error = errno == ENOENT ? std::string("no such file")
                            : std::string("cannot open (") + std::strerror(errno) + ")";
    return false;
  }
  if (!CheckStat(st, maxBytes, error))
  {
    return false;
  }
  Remember(st);
  if (size)
  {
    *size = static_cast<std::uint64_t>(st.st_size);
  }
  return true;
}

bool ReadInputFile(
  const std::string& path, std::uint64_t maxBytes, std::string& content, std::string& error)
{
  content.clear();
  if (!CheckInputFile(path, maxBytes, error))
  {
    return false;
  }
  // O_NONBLOCK: should the name have become a FIFO since the check, open
  // returns at once instead of waiting for a writer; fstat then refuses it.
  const int fd = open(path.c_str(), O_RDONLY | O_NONBLOCK | O_NOCTTY | O_CLOEXEC);
  if (fd < 0)
  {
    error = std::string("cannot open (") + std::strerror(errno) + ")";
    return false;
  }
  struct stat st;
  bool ok = fstat(fd, &st) == 0 && CheckStat(st, maxBytes, error);
  if (ok)
  {
    content.resize(static_cast<std::size_t>(st.st_size));
    std::size_t got = 0;
    while (ok)
    {
      if (got == content.size())
      {
        // Read one byte past the size: a file that grew is refused, not cut.
        char probe;
        const ssize_t n = read(fd, &probe, 1);
        if (n > 0)
        {
          error = "changed size while it was read";
          ok = false;
        }
        break;
      }
      const ssize_t n = read(fd, &content[got], content.size() - got);
      if (n < 0 && errno == EINTR)
      {
        continue;
      }
      if (n < 0)
      {
        error = std::string("cannot read (") + std::strerror(errno) + ")";
        ok = false;
      }
      else if (n == 0)
      {
        content.resize(got); // shrank while read: what is there
        break;
      }
      got += static_cast<std::size_t>(n);
    }
  }
  else if (error.empty())
  {
    error = std::string("cannot open (") + std::strerror(errno) + ")";
  }
  close(fd);
  if (!ok)
  {
    content.clear();
  }
  return ok;
}

bool IsInputFile(const std::string& path)
{
  struct stat st;
  if (path.find('\0') != std::string::npos || stat(path.c_str(), &st) != 0)
  {
    return false;
  }
  std::lock_guard<std::mutex> lock(InputsMutex());
  return Inputs().count({ st.st_dev, st.st_ino }) > 0;
}

std::uint64_t MemoryLimit()
{
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGESIZE);
  std::uint64_t limit = pages > 0 && pageSize > 0
    ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize)
    : 0;
  for (int resource : { RLIMIT_AS, RLIMIT_DATA })
  {
    struct rlimit rl;
    if (getrlimit(resource, &rl) == 0 && rl.rlim_cur != RLIM_INFINITY &&
      (limit == 0 || static_cast<std::uint64_t>(rl.rlim_cur) < limit))
    {
      limit = static_cast<std::uint64_t>(rl.rlim_cur);
    }
  }
  return limit;
}
}
