// SPDX-License-Identifier: BSD-3-Clause
// Hostile GTFS input: devices, FIFOs and huge sparse files as feed files,
// zip bombs, frequency and stop-times expansion bombs, absurd times and a NUL
// in the feed's name. Each case runs in a child process under a 4 GiB
// address-space limit and a time limit, so a regression fails the case (a
// crash, a timeout or a peak resident size over 600 MiB) instead of eating the
// machine's memory or hanging; it must end in one error line naming the file.
#include "MiniBayGTFSFeed.h"
#include "MiniBayGTFSTestFeed.h"
#include "vtkMiniBayGTFSReader.h"

#include <vtkCommand.h>
#include <vtkExecutive.h>
#include <vtkInformation.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkStreamingDemandDrivenPipeline.h>

#include <csignal>
#include <cstring>
#include <functional>
#include <limits>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

// AddressSanitizer (gcc: __SANITIZE_ADDRESS__; clang: __has_feature).
#if defined(__SANITIZE_ADDRESS__)
#define MINIBAY_TEST_UNDER_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MINIBAY_TEST_UNDER_ASAN 1
#endif
#endif
#ifndef MINIBAY_TEST_UNDER_ASAN
#define MINIBAY_TEST_UNDER_ASAN 0
#endif

namespace gtfs = minibay::gtfs;
using minibay_test::Files;

namespace
{
constexpr std::uint64_t MiBytes = std::uint64_t(1) << 20;
constexpr std::uint64_t GiBytes = std::uint64_t(1) << 30;

struct ErrorCatcher : vtkCommand
{
  static ErrorCatcher* New() { return new ErrorCatcher; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    this->Messages.push_back(static_cast<const char*>(data));
  }
  std::vector<std::string> Messages;
};

bool Contains(const std::string& s, const std::string& part)
{
  return s.find(part) != std::string::npos;
}

/// What a case's child reports: its error (or "OK ..."), its peak memory, how it ended.
struct Outcome
{
  std::string Text;
  long PeakMiB = 0;
  double Seconds = 0;
  std::string Death; ///< empty when the child exited normally
};

/// Run f in a child with a 4 GiB address space and a time limit.
Outcome InChild(const std::function<std::string()>& f, unsigned seconds)
{
  int fds[2];
  Outcome o;
  if (pipe(fds) != 0)
  {
    o.Death = "no pipe";
    return o;
  }
  timeval t0, t1;
  gettimeofday(&t0, nullptr);
  const pid_t pid = fork();
  if (pid == 0)
  {
    close(fds[0]);
#if !MINIBAY_TEST_UNDER_ASAN
    // (AddressSanitizer reserves terabytes of address space: there the peak
    // resident size checked below is the memory bound.)
    rlimit rl{ 4 * GiBytes, 4 * GiBytes };
    setrlimit(RLIMIT_AS, &rl);
#endif
    alarm(seconds);
    const std::string text = f();
    size_t done = 0;
    while (done < text.size())
    {
      const ssize_t n = write(fds[1], text.data() + done, text.size() - done);
      if (n <= 0)
      {
        break;
      }
      done += static_cast<size_t>(n);
    }
    _exit(0);
  }
  close(fds[1]);
  char buf[4096];
  ssize_t n;
  while ((n = read(fds[0], buf, sizeof(buf))) > 0)
  {
    o.Text.append(buf, static_cast<size_t>(n));
  }
  close(fds[0]);
  int status = 0;
  rusage ru{};
  wait4(pid, &status, 0, &ru);
  gettimeofday(&t1, nullptr);
  o.Seconds = (t1.tv_sec - t0.tv_sec) + 1e-6 * (t1.tv_usec - t0.tv_usec);
  o.PeakMiB = ru.ru_maxrss / 1024;
  if (WIFSIGNALED(status))
  {
    o.Death = WTERMSIG(status) == SIGALRM ? "timed out" : std::string("killed by ") + strsignal(WTERMSIG(status));
  }
  return o;
}

/// ReadFeedFiles then Parse: the error, or "OK".
std::string LoadMessage(const std::string& path)
{
  gtfs::Feed feed;
  std::string message;
  return gtfs::Load(path, feed, nullptr, &message) ? std::string("OK") : message;
}

/// The reader on a feed at a time: its first error, or "OK <trains> trains".
std::string ReaderMessage(const std::string& path, const std::function<void(vtkMiniBayGTFSReader*)>& setup,
  double time, bool pipelineTime = false)
{
  vtkNew<vtkMiniBayGTFSReader> reader;
  vtkNew<ErrorCatcher> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(path.c_str());
  reader->SetServiceDate("2024-07-03");
  if (setup)
  {
    setup(reader);
  }
  reader->SetTime(time);
  if (pipelineTime)
  {
    reader->UpdateInformation();
    reader->GetOutputInformation(vtkMiniBayGTFSReader::TRAINS)
      ->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), time);
  }
  reader->Update(vtkMiniBayGTFSReader::TRAINS);
  if (!errors->Messages.empty())
  {
    // "ERROR: In <file>, line <n>\n<class> (<address>): <message>\n\n": the message.
    std::string m = errors->Messages[0];
    const size_t at = m.find("): ", m.find('\n'));
    m = at == std::string::npos ? m : m.substr(at + 3);
    return m.substr(0, m.find_last_not_of('\n') + 1);
  }
  vtkPolyData* trains = reader->GetOutput(vtkMiniBayGTFSReader::TRAINS);
  for (vtkIdType i = 0; i < trains->GetNumberOfPoints(); ++i)
  {
    double p[3];
    trains->GetPoint(i, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return "OK but train " + std::to_string(i) + " is at a non-finite point";
    }
  }
  return "OK " + std::to_string(trains->GetNumberOfPoints()) + " trains";
}

/// A sparse file of a size (no disk used).
bool Sparse(const std::string& path, std::uint64_t size)
{
  std::remove(path.c_str());
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const bool ok = fd >= 0 && ftruncate(fd, static_cast<off_t>(size)) == 0;
  if (fd >= 0)
  {
    close(fd);
  }
  return ok;
}

void Link(const std::string& target, const std::string& path)
{
  std::remove(path.c_str());
  if (symlink(target.c_str(), path.c_str()) != 0)
  {
    std::cerr << "cannot link " << path << "\n";
  }
}

void Fifo(const std::string& path)
{
  std::remove(path.c_str());
  if (mkfifo(path.c_str(), 0600) != 0)
  {
    std::cerr << "cannot make FIFO " << path << "\n";
  }
}

/// A zip of files whose central directory then declares other uncompressed sizes.
bool ZipDeclaring(const std::string& path, const Files& files, const std::map<std::string, std::uint32_t>& declared)
{
  if (!minibay_test::WriteZip(path, files))
  {
    return false;
  }
  std::fstream z(path, std::ios::in | std::ios::out | std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(z)), std::istreambuf_iterator<char>());
  const std::string sig("PK\x01\x02", 4);
  for (size_t at = bytes.find(sig); at != std::string::npos; at = bytes.find(sig, at + 4))
  {
    auto u16 = [&](size_t o) { return unsigned(std::uint8_t(bytes[at + o])) | unsigned(std::uint8_t(bytes[at + o + 1])) << 8; };
    const std::string name = bytes.substr(at + 46, u16(28));
    const auto it = declared.find(name);
    if (it != declared.end())
    {
      for (int k = 0; k < 4; ++k)
      {
        bytes[at + 24 + k] = static_cast<char>((it->second >> (8 * k)) & 0xff);
      }
    }
  }
  z.seekp(0);
  z.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return z.good();
}

/// The tiny feed with a frequencies.txt.
Files WithFrequencies(const std::string& rows)
{
  Files f = minibay_test::TinyFeed();
  f["frequencies.txt"] = "trip_id,start_time,end_time,headway_secs\n" + rows;
  return f;
}
}

int TestMiniBayGTFSHostileInput(int, char*[])
{
  using minibay_test::Temp;
  using minibay_test::TinyFeed;
  using minibay_test::WriteFolder;
  struct Case
  {
    const char* Class;
    const char* Name;
    std::function<std::string()> Run;
    const char* Expect; ///< substring of the child's text
    unsigned Seconds = 60;
  };
  const std::string ok = Temp("gtfs_hostile_ok");
  WriteFolder(ok, TinyFeed());
  auto folderWith = [&](const std::string& name, const std::function<void(const std::string&)>& make) {
    const std::string dir = Temp("gtfs_hostile_" + name);
    WriteFolder(dir, TinyFeed());
    make(dir);
    return dir;
  };
  std::vector<Case> cases;

  // 1. Unbounded reads: devices, FIFOs, huge files, a total over the feed's limit.
  cases.push_back({ "reads", "stops.txt -> /dev/zero", [&] {
    return LoadMessage(folderWith("zero", [](const std::string& d) { Link("/dev/zero", d + "/stops.txt"); }));
  }, "stops.txt: is a device, not a regular file" });
  cases.push_back({ "reads", "stops.txt -> /dev/urandom", [&] {
    return LoadMessage(folderWith("urandom", [](const std::string& d) { Link("/dev/urandom", d + "/stops.txt"); }));
  }, "stops.txt: is a device, not a regular file" });
  cases.push_back({ "reads", "stops.txt a 3 GiB sparse file", [&] {
    return LoadMessage(folderWith("sparse", [](const std::string& d) { Sparse(d + "/stops.txt", 3 * GiBytes); }));
  }, "stops.txt: is 3.0 GiB, more than the 1.0 GiB" });
  cases.push_back({ "reads", "stops.txt a FIFO", [&] {
    return LoadMessage(folderWith("fifo", [](const std::string& d) { Fifo(d + "/stops.txt"); }));
  }, "stops.txt: is a FIFO, not a regular file", 20 });
  cases.push_back({ "reads", "shapes.txt (optional) a link to a FIFO", [&] {
    return LoadMessage(folderWith("fifolink", [](const std::string& d) {
      Fifo(d + "/pipe");
      Link(d + "/pipe", d + "/shapes.txt");
    }));
  }, "shapes.txt: is a FIFO, not a regular file", 20 });
  cases.push_back({ "reads", "three 900 MiB files (2.6 GiB in all)", [&] {
    return LoadMessage(folderWith("total", [](const std::string& d) {
      for (const char* n : { "stops.txt", "shapes.txt", "stop_times.txt" })
      {
        Sparse(d + "/" + n, 900 * MiBytes);
      }
    }));
  }, "the feed's files are 2.6 GiB, more than" });
  cases.push_back({ "reads", "the feed /dev/zero", [] { return LoadMessage("/dev/zero"); },
    "/dev/zero: is a device, not a regular file" });
  cases.push_back({ "reads", "the feed a FIFO", [&] {
    Fifo(Temp("gtfs_hostile_feed.fifo"));
    return ReaderMessage(Temp("gtfs_hostile_feed.fifo"), nullptr, 8 * 3600);
  }, "gtfs_hostile_feed.fifo: is a FIFO, not a regular file", 20 });
  cases.push_back({ "reads", "the feed a 3 GiB sparse .zip", [&] {
    Sparse(Temp("gtfs_hostile_sparse.zip"), 3 * GiBytes);
    return LoadMessage(Temp("gtfs_hostile_sparse.zip"));
  }, "gtfs_hostile_sparse.zip: is 3.0 GiB, more than the 2.0 GiB" });

  // 2. Zip bombs: declared sizes over the limits (checked before any
  // allocation), sizes that lie, too many entries, the memory limit.
  cases.push_back({ "zip", "six members declaring 1.9 GiB each", [&] {
    Files f = TinyFeed();
    std::map<std::string, std::uint32_t> declared;
    for (const char* n : { "agency.txt", "routes.txt", "stops.txt", "trips.txt", "stop_times.txt", "shapes.txt" })
    {
      declared[n] = static_cast<std::uint32_t>(1.9 * GiBytes);
    }
    ZipDeclaring(Temp("gtfs_hostile_bomb.zip"), f, declared);
    return LoadMessage(Temp("gtfs_hostile_bomb.zip"));
  }, "gtfs_hostile_bomb.zip: the feed's files are 11.4 GiB uncompressed, more than" });
  cases.push_back({ "zip", "a member declaring 900 MiB, holding less", [&] {
    ZipDeclaring(Temp("gtfs_hostile_lie.zip"), TinyFeed(), { { "stops.txt", 900 * MiBytes } });
    return LoadMessage(Temp("gtfs_hostile_lie.zip"));
  }, "gtfs_hostile_lie.zip: stops.txt: " });
  // The memory limit is the child's 4 GiB address space, which is not set
  // under AddressSanitizer.
  if (!MINIBAY_TEST_UNDER_ASAN)
  {
    cases.push_back({ "zip", "two members declaring 700 MiB under a 4 GiB memory limit", [&] {
      ZipDeclaring(Temp("gtfs_hostile_memory.zip"), TinyFeed(),
        { { "stops.txt", 700 * MiBytes }, { "shapes.txt", 700 * MiBytes } });
      return LoadMessage(Temp("gtfs_hostile_memory.zip"));
    }, "gtfs_hostile_memory.zip: the feed's files are 1.4 GiB uncompressed, more than the 1.0 GiB (a quarter of the 4.0 GiB" });
  }
  cases.push_back({ "zip", "a member declaring 10 bytes, holding more", [&] {
    ZipDeclaring(Temp("gtfs_hostile_short.zip"), TinyFeed(), { { "stops.txt", 10 } });
    return LoadMessage(Temp("gtfs_hostile_short.zip"));
  }, "gtfs_hostile_short.zip: stops.txt: " });
  // A member declaring 10 bytes and inflating 200: the bytes inflated are
  // counted against the file's and the feed's limits (small limits here).
  auto lyingMember = [&](std::uint64_t fileBytes, std::uint64_t memory) {
    ZipDeclaring(Temp("gtfs_hostile_inflate.zip"), { { "stops.txt", std::string(200, 'x') } }, { { "stops.txt", 10 } });
    gtfs::Limits limits;
    limits.FileBytes = fileBytes;
    limits.Memory = memory;
    gtfs::FeedFiles files;
    std::string message;
    return gtfs::ReadFeedFiles(Temp("gtfs_hostile_inflate.zip"), files, &message, limits) ? std::string("OK") : message;
  };
  cases.push_back({ "zip", "a member inflating past its file limit (limits)", [&] { return lyingMember(50, 0); },
    "gtfs_hostile_inflate.zip: stops.txt: inflates to more than the 50 bytes a feed file may be" });
  cases.push_back({ "zip", "a member inflating past the feed's limit (limits)", [&] { return lyingMember(GiBytes, 256); },
    "stops.txt: the feed's files inflate to more than the 64 bytes (a quarter of the 256 bytes this process may use)" });
  cases.push_back({ "zip", "10001 entries", [&] {
    Files f = TinyFeed();
    for (int i = 0; i < 10001 - static_cast<int>(TinyFeed().size()); ++i)
    {
      f["extra/" + std::to_string(i) + ".txt"] = "";
    }
    minibay_test::WriteZip(Temp("gtfs_hostile_entries.zip"), f);
    return LoadMessage(Temp("gtfs_hostile_entries.zip"));
  }, "gtfs_hostile_entries.zip: 10001 entries, more than the 10000" });

  cases.push_back({ "zip", "an end record declaring 60000 entries (read before libzip's directory)", [&] {
    const std::string path = Temp("gtfs_hostile_eocd.zip");
    minibay_test::WriteZip(path, TinyFeed());
    std::fstream z(path, std::ios::in | std::ios::out | std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(z)), std::istreambuf_iterator<char>());
    const size_t at = bytes.rfind(std::string("PK\x05\x06", 4));
    for (size_t o : { at + 8, at + 10 })
    {
      bytes[o] = static_cast<char>(60000 & 0xff);
      bytes[o + 1] = static_cast<char>(60000 >> 8);
    }
    z.seekp(0);
    z.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    z.close();
    return LoadMessage(path);
  }, "gtfs_hostile_eocd.zip: 60000 entries, more than the 10000" });

  // 3. Expansion bombs: frequencies, stop times on long shapes, trains at once.
  cases.push_back({ "expansion", "frequencies: 200 trips a second for 48 h", [&] {
    std::string rows;
    for (int i = 0; i < 200; ++i)
    {
      rows += "T1,00:00:00,48:00:00,1\n";
    }
    WriteFolder(Temp("gtfs_hostile_freq"), WithFrequencies(rows));
    return ReaderMessage(Temp("gtfs_hostile_freq"), nullptr, 8 * 3600);
  }, "frequencies.txt:7: column 'headway_secs': the feed's frequencies make more than 1000000 trips" });
  cases.push_back({ "expansion", "frequencies: headway 1e-300 s", [&] {
    WriteFolder(Temp("gtfs_hostile_headway"), WithFrequencies("T1,06:00:00,07:00:00,1e-300\n"));
    return ReaderMessage(Temp("gtfs_hostile_headway"), nullptr, 8 * 3600);
  }, "frequencies.txt:2: column 'headway_secs': '1e-300' is not a positive number of seconds", 20 });
  cases.push_back({ "expansion", "one million trains at once", [&] {
    std::string rows;
    for (int i = 0; i < 1000; ++i)
    {
      rows += "T1,06:00:00,06:16:40,1\n";
    }
    Files f = WithFrequencies(rows);
    f["stop_times.txt"] = "trip_id,arrival_time,departure_time,stop_id,stop_sequence\n"
                          "T1,06:00:00,06:00:00,A,1\nT1,18:00:00,18:00:00,C,2\n"
                          "T2,23:58:00,23:58:00,A,1\nT2,24:06:00,24:06:00,C,2\n";
    WriteFolder(Temp("gtfs_hostile_trains"), f);
    return ReaderMessage(Temp("gtfs_hostile_trains"), [](vtkMiniBayGTFSReader* r) { r->SetNumberOfCars(20); }, 12 * 3600);
  }, "1000000 trains running at 12:00:00, more than the 100000" });
  cases.push_back({ "expansion", "20,000 stops on a 200,000-point shape", [&] {
    Files f = TinyFeed();
    std::ostringstream shape, times;
    shape << "shape_id,shape_pt_lat,shape_pt_lon,shape_pt_sequence\n";
    for (int i = 0; i < 200000; ++i)
    {
      shape << "S1,37.75," << -122.451 + 0.025 * i / 200000.0 << "," << i << "\n";
    }
    times << "trip_id,arrival_time,departure_time,stop_id,stop_sequence\n";
    for (int i = 0; i < 20000; ++i)
    {
      times << "T1,08:00:00,08:00:00," << (i < 10000 ? "A" : "C") << "," << i << "\n";
    }
    f["shapes.txt"] = shape.str();
    f["stop_times.txt"] = times.str();
    WriteFolder(Temp("gtfs_hostile_pairs"), f);
    return ReaderMessage(Temp("gtfs_hostile_pairs"), nullptr, 8 * 3600);
  }, "trip 'T1': 20000 stops on shape 'S1' of 200000 points", 20 });

  cases.push_back({ "expansion", "stop_times.txt over a 64 KiB records budget (limits)", [&] {
    Files f = TinyFeed();
    std::string& times = f["stop_times.txt"];
    for (int i = 0; i < 2000; ++i)
    {
      times += "T1,08:10:00,08:10:00,C," + std::to_string(10 + i) + "\n";
    }
    gtfs::Limits limits;
    limits.TableBytes = 64 * 1024;
    gtfs::Feed feed;
    std::string message;
    return gtfs::Parse(f, feed, nullptr, &message, limits) ? std::string("OK") : message;
  }, "the file's records need more memory than the 65536 bytes a file's records may take" });

  // 4. Absurd times: the reader's time and the feed's distances.
  for (double t : { 1e308, -1e308 })
  {
    cases.push_back({ "times", t > 0 ? "Time 1e308" : "Time -1e308",
      [&ok, t] { return ReaderMessage(ok, nullptr, t); }, "OK 0 trains" });
  }
  cases.push_back({ "times", "Time NaN",
    [&ok] { return ReaderMessage(ok, nullptr, std::numeric_limits<double>::quiet_NaN()); },
    "Time: nan is not a time" });
  cases.push_back({ "times", "UPDATE_TIME_STEP inf",
    [&ok] { return ReaderMessage(ok, nullptr, std::numeric_limits<double>::infinity(), true); },
    "Time: inf is not a time" });
  cases.push_back({ "times", "UPDATE_TIME_STEP -1e308",
    [&ok] { return ReaderMessage(ok, nullptr, -1e308, true); }, "OK 0 trains" });
  cases.push_back({ "times", "shape_dist_traveled up to 1.7e308", [&] {
    Files f = TinyFeed();
    // Distances near the double's range: the trains stay at finite positions.
    f["shapes.txt"] = "shape_id,shape_pt_lat,shape_pt_lon,shape_pt_sequence,shape_dist_traveled\n"
                      "S1,37.75,-122.451,0,0\nS1,37.75,-122.44,1,1e308\nS1,37.75,-122.426,2,1.7e308\n";
    f["stop_times.txt"] = "trip_id,arrival_time,departure_time,stop_id,stop_sequence,shape_dist_traveled\n"
                          "T1,08:00:00,08:00:00,A,1,0\nT1,08:04:00,08:04:30,B,2,1.7e308\nT1,08:08:00,08:08:00,C,3,1.7e308\n";
    WriteFolder(Temp("gtfs_hostile_dist"), f);
    return ReaderMessage(Temp("gtfs_hostile_dist"), nullptr, 8 * 3600 + 120);
  }, "OK 1 trains" });
  cases.push_back({ "times", "service to 9999-12-31, date 9999-12-31", [&] {
    Files f = TinyFeed();
    f["calendar.txt"] = "service_id,monday,tuesday,wednesday,thursday,friday,saturday,sunday,start_date,end_date\n"
                        "WK,1,1,1,1,1,1,1,00000101,99991231\n";
    WriteFolder(Temp("gtfs_hostile_calendar"), f);
    return ReaderMessage(Temp("gtfs_hostile_calendar"), [](vtkMiniBayGTFSReader* r) { r->SetServiceDate("9999-12-31"); },
      8 * 3600 + 120);
  }, "OK 1 trains" });

  // 5. A NUL in the feed's name would open another file.
  cases.push_back({ "nul", "NUL in a folder feed's name", [&ok] {
    return LoadMessage(ok + std::string(1, '\0') + ".zip");
  }, "the file name holds a NUL character" });
  cases.push_back({ "nul", "NUL in ReadFeedFiles", [&ok] {
    gtfs::FeedFiles files;
    std::string message;
    return gtfs::ReadFeedFiles(ok + std::string(1, '\0') + "/x", files, &message) ? std::string("OK") : message;
  }, "the file name holds a NUL character" });

  int failures = 0;
  std::map<std::string, int> failed, total;
  for (const auto& c : cases)
  {
    const Outcome o = InChild(c.Run, c.Seconds);
    const bool pass = o.Death.empty() && Contains(o.Text, c.Expect) && o.Text.find('\n') == std::string::npos &&
      o.PeakMiB < 600;
    std::cout << (pass ? "ok   " : "FAIL ") << "[" << c.Class << "] " << c.Name << ": "
              << (o.Death.empty() ? o.Text : o.Death) << " (" << o.PeakMiB << " MiB peak, " << o.Seconds << " s)\n";
    if (!pass)
    {
      std::cout << "     expected: " << c.Expect << "\n";
    }
    failures += pass ? 0 : 1;
    failed[c.Class] += pass ? 0 : 1;
    total[c.Class] += 1;
  }
  for (const auto& t : total)
  {
    std::cout << "class " << t.first << ": " << failed[t.first] << " of " << t.second << " cases failed\n";
  }
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
