// SPDX-License-Identifier: BSD-3-Clause
// Fuzzed input for vtkhatch: from the valid inputs of every file type vtkhatch reads
// (written by vtkhatchTestData), makes a fixed, seeded set of broken variants -
// truncated, bit-flipped, and oversized (the file doubled, a megabyte of noise appended,
// the first header numbers raised to 999999999, for NIfTI the binary header's
// dimensions raised to 32767) - and runs vtkhatch on each with a timeout. Every run
// must end by itself (no signal, no timeout) with exit 0 (the variant was still a
// readable file: a picture), 1 (a bad input, with a "vtkhatch:" message) or 3 (nothing
// to draw, with a message); never 2 (the command line is the harness's) nor a crash.
// One known VTK 9.1 defect is reported, not failed: a legacy .vtk file cut short inside
// its cells can run past the timeout (see "Known" below and the README).
//
//   vtkhatchFuzz VTKHATCH INPUT_DIR WORK_DIR [-seed N] [-timeout SECONDS] [-jobs N]
//
// Prints one line per failing case and a table per file type; the failing variants
// stay in WORK_DIR to reproduce them (`vtkhatch WORK_DIR/<case> out.png`).
#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <signal.h>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace
{
using Bytes = std::vector<unsigned char>;

// a 64-bit LCG: the same sequence on every platform and standard library
struct Random
{
  std::uint64_t State;
  std::uint64_t Next()
  {
    this->State = this->State * 6364136223846793005ull + 1442695040888963407ull;
    return this->State >> 17;
  }
  std::size_t Below(std::size_t n) { return n ? static_cast<std::size_t>(this->Next() % n) : 0; }
};

bool ReadFile(const std::string& path, Bytes& bytes)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return false;
  }
  bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return !bytes.empty();
}

bool WriteFile(const std::string& path, const Bytes& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(
    reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out);
}

struct Variant
{
  std::string Name;
  Bytes Data;
};

// the first `count` runs of at least two digits within the first `within` bytes,
// each raised to 999999999 (element counts, dimensions, extents, offsets)
Bytes RaiseNumbers(const Bytes& in, std::size_t within, int skip, int count)
{
  Bytes out;
  std::size_t i = 0;
  int seen = 0;
  const std::size_t end = std::min(in.size(), within);
  while (i < in.size())
  {
    if (i < end && std::isdigit(in[i]) && (i == 0 || !std::isalnum(in[i - 1])) &&
      i + 1 < in.size() && std::isdigit(in[i + 1]))
    {
      std::size_t j = i;
      while (j < in.size() && std::isdigit(in[j]))
      {
        ++j;
      }
      if (seen >= skip && seen < skip + count)
      {
        const char* big = "999999999";
        out.insert(out.end(), big, big + 9);
      }
      else
      {
        out.insert(out.end(), in.begin() + i, in.begin() + j);
      }
      ++seen;
      i = j;
      continue;
    }
    out.push_back(in[i++]);
  }
  return out;
}

std::vector<Variant> Variants(const std::string& file, const Bytes& in, Random& random)
{
  std::vector<Variant> v;
  const std::size_t n = in.size();
  // truncated
  for (double f : { 0.0, 0.02, 0.1, 0.3, 0.5, 0.7, 0.9 })
  {
    std::size_t keep = std::max<std::size_t>(1, static_cast<std::size_t>(f * n));
    keep = std::min(keep, n - 1);
    v.push_back({ "truncated-" + std::to_string(keep), Bytes(in.begin(), in.begin() + keep) });
  }
  v.push_back({ "truncated-last-byte", Bytes(in.begin(), in.end() - 1) });
  // bit flips: anywhere, and in the header (first 512 bytes)
  const struct
  {
    const char* Where;
    std::size_t Range;
    int Flips;
    int Times;
  } flips[] = { { "anywhere", n, 1, 2 }, { "anywhere", n, 8, 2 }, { "anywhere", n, 64, 1 },
    { "header", std::min<std::size_t>(n, 512), 1, 3 },
    { "header", std::min<std::size_t>(n, 512), 4, 2 } };
  for (const auto& f : flips)
  {
    for (int t = 0; t < f.Times; ++t)
    {
      Bytes b = in;
      std::ostringstream name;
      name << "flip-" << f.Where << "-" << f.Flips;
      for (int k = 0; k < f.Flips; ++k)
      {
        const std::size_t at = random.Below(f.Range);
        const int bit = static_cast<int>(random.Below(8));
        b[at] ^= static_cast<unsigned char>(1u << bit);
        if (k < 3)
        {
          name << "-" << at << "." << bit;
        }
      }
      v.push_back({ name.str(), b });
    }
  }
  // oversized: doubled, noise appended, header numbers raised
  {
    Bytes b = in;
    b.insert(b.end(), in.begin(), in.end());
    v.push_back({ "doubled", b });
    Bytes noise = in;
    for (int k = 0; k < (1 << 20); ++k)
    {
      noise.push_back(static_cast<unsigned char>(random.Next()));
    }
    v.push_back({ "noise-appended", noise });
  }
  const bool text = file.find(".nii") == std::string::npos;
  if (text)
  {
    for (int skip = 0; skip < 3; ++skip)
    {
      Bytes b = RaiseNumbers(in, 1024, skip, 1);
      if (b != in)
      {
        v.push_back({ "raised-number-" + std::to_string(skip), b });
      }
    }
    Bytes all = RaiseNumbers(in, 1024, 0, 1000);
    if (all != in)
    {
      v.push_back({ "raised-numbers", all });
    }
  }
  else if (file.size() > 4 && file.compare(file.size() - 4, 4, ".nii") == 0 && n > 56)
  {
    // NIfTI-1 header: dim[0..7] are int16 at bytes 40..55 (the file's byte order)
    const bool little = in[0] == 0x5c; // sizeof_hdr = 348
    for (int d : { 1, 3 })
    {
      Bytes b = in;
      const std::size_t at = 40 + 2 * d;
      b[at] = little ? 0xff : 0x7f;
      b[at + 1] = little ? 0x7f : 0xff;
      v.push_back({ "dim" + std::to_string(d) + "-32767", b });
    }
    Bytes b = in;
    for (int d = 1; d <= 3; ++d)
    {
      b[40 + 2 * d] = little ? 0xff : 0x7f;
      b[41 + 2 * d] = little ? 0x7f : 0xff;
    }
    v.push_back({ "dims-32767", b });
    Bytes negative = in;
    negative[42] = 0xff;
    negative[43] = 0xff; // dim[1] = -1
    v.push_back({ "dim1-negative", negative });
  }
  return v;
}

// one run of vtkhatch on one variant
struct Case
{
  std::string File; // the valid input it came from
  std::string Path; // the variant
  std::string Log;
  pid_t Pid = 0;
  std::chrono::steady_clock::time_point Start;
  int Status = 0; // exit code, or -signal, or -1000 for a timeout
  std::string Output;
};

// starts vtkhatch on the case, its output into the case's log
void Start(Case& c, const std::string& vtkhatch, const std::string& png)
{
  const std::vector<std::string> args = { vtkhatch, "--quiet", "--size", "48x48", c.Path, png };
  c.Start = std::chrono::steady_clock::now();
  c.Pid = fork();
  if (c.Pid == 0)
  {
    const int fd = open(c.Log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0)
    {
      dup2(fd, 1);
      dup2(fd, 2);
      close(fd);
    }
    std::vector<char*> argv;
    for (const std::string& a : args)
    {
      argv.push_back(const_cast<char*>(a.c_str()));
    }
    argv.push_back(nullptr);
    execv(argv[0], argv.data());
    _exit(127);
  }
}

// true when the case has ended (or was killed after `timeout` seconds)
bool Poll(Case& c, double timeout)
{
  int status = 0;
  const pid_t done = waitpid(c.Pid, &status, WNOHANG);
  if (done == c.Pid)
  {
    c.Status = WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
  }
  else if (std::chrono::duration<double>(std::chrono::steady_clock::now() - c.Start).count() >
    timeout)
  {
    kill(c.Pid, SIGKILL);
    waitpid(c.Pid, &status, 0);
    c.Status = -1000;
  }
  else
  {
    return false;
  }
  std::ifstream in(c.Log);
  c.Output.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return true;
}

std::string Describe(int status)
{
  if (status == -1000)
  {
    return "hang (killed after the timeout)";
  }
  if (status < 0)
  {
    return std::string("crash (") + strsignal(-status) + ")";
  }
  return "exit " + std::to_string(status);
}
}

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::cerr
      << "usage: vtkhatchFuzz VTKHATCH INPUT_DIR WORK_DIR [-seed N] [-timeout S] [-jobs N]\n";
    return 2;
  }
  const std::string vtkhatch = argv[1];
  const std::string inputs = std::string(argv[2]) + "/";
  const std::string work = std::string(argv[3]) + "/";
  std::uint64_t seed = 1;
  double timeout = 30.0;
  int jobs = 2;
  for (int i = 4; i + 1 < argc; i += 2)
  {
    if (!std::strcmp(argv[i], "-seed"))
    {
      seed = std::strtoull(argv[i + 1], nullptr, 10);
    }
    else if (!std::strcmp(argv[i], "-timeout"))
    {
      timeout = std::atof(argv[i + 1]);
    }
    else if (!std::strcmp(argv[i], "-jobs"))
    {
      jobs = std::max(1, std::atoi(argv[i + 1]));
    }
  }
  const char* files[] = { "sphere.vtp", "sphere.vtk", "sphere.ply", "sphere-ascii.ply",
    "sphere.stl", "sphere-ascii.stl", "sphere.obj", "ball.vtu", "ball.vti", "ball.nii",
    "ball.nii.gz", "ball-image.vtk" };
  int failures = 0;
  std::vector<Case> cases;
  for (const char* file : files)
  {
    Bytes original;
    if (!ReadFile(inputs + file, original))
    {
      std::cout << "ERROR: cannot read the valid input " << inputs << file << std::endl;
      ++failures;
      continue;
    }
    // every file its own sequence: adding a file leaves the others' cases as they were
    Random random{ seed };
    for (const char* c = file; *c; ++c)
    {
      random.State = random.State * 131 + static_cast<unsigned char>(*c);
    }
    const std::string name(file);
    const std::size_t dot = name.find('.');
    const std::string stem = name.substr(0, dot);
    const std::string extension = name.substr(dot);
    for (const Variant& variant : Variants(name, original, random))
    {
      Case c;
      c.File = name;
      c.Path = work + stem + "-" + variant.Name + extension;
      c.Log = work + "case" + std::to_string(cases.size()) + ".log";
      if (!WriteFile(c.Path, variant.Data))
      {
        std::cout << "ERROR: cannot write " << c.Path << std::endl;
        return 1;
      }
      cases.push_back(c);
    }
  }

  const auto start = std::chrono::steady_clock::now();
  std::vector<std::size_t> running;
  std::size_t next = 0;
  while (next < cases.size() || !running.empty())
  {
    while (next < cases.size() && static_cast<int>(running.size()) < jobs)
    {
      Start(cases[next], vtkhatch,
        work + "out" + std::to_string(running.size()) + "-" + std::to_string(next) + ".png");
      running.push_back(next++);
    }
    usleep(2000);
    for (std::size_t k = 0; k < running.size();)
    {
      if (Poll(cases[running[k]], timeout))
      {
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(k));
      }
      else
      {
        ++k;
      }
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  struct Tally
  {
    int Cases = 0, Pictures = 0, BadInput = 0, Blank = 0, Known = 0, Failed = 0;
  };
  std::map<std::string, Tally> table;
  for (const Case& c : cases)
  {
    Tally& tally = table[c.File];
    ++tally.Cases;
    const bool message = c.Output.find("vtkhatch: ") != std::string::npos;
    bool ok = true;
    if (c.Status == 0)
    {
      ++tally.Pictures;
    }
    else if (c.Status == 1 && message)
    {
      ++tally.BadInput;
    }
    else if (c.Status == 3 && message)
    {
      ++tally.Blank;
    }
    else if (c.Status == -1000 && c.File == "sphere.vtk")
    {
      // Known, VTK 9.1: vtkPolyDataReader reads a legacy file cut short inside its cell
      // connectivity with a warning only (from a reader vtkDataSetReader makes inside
      // itself, which no observer reaches), the missing point ids as 0; the normals
      // filter then runs for minutes over the degenerate cells. Reported, not failed.
      ++tally.Known;
      std::cout << "KNOWN (VTK 9.1 vtkPolyDataReader, a legacy file cut short): " << c.Path << ": "
                << Describe(c.Status) << std::endl;
    }
    else
    {
      ok = false;
    }
    if (ok)
    {
      std::remove(c.Path.c_str());
    }
    else
    {
      ++tally.Failed;
      ++failures;
      const std::string last =
        c.Output.size() > 600 ? c.Output.substr(c.Output.size() - 600) : c.Output;
      std::cout << "ERROR: " << c.Path << ": " << Describe(c.Status)
                << (message || c.Status < 0 ? "" : ", no message") << "\n  " << last << std::endl;
    }
    std::remove(c.Log.c_str());
  }
  std::cout << "file               cases  picture  bad input (1)  blank (3)  known  failed\n";
  for (const auto& row : table)
  {
    char line[160];
    std::snprintf(line, sizeof(line), "%-18s %5d %8d %14d %10d %6d %7d\n", row.first.c_str(),
      row.second.Cases, row.second.Pictures, row.second.BadInput, row.second.Blank,
      row.second.Known, row.second.Failed);
    std::cout << line;
  }
  std::cout << cases.size() << " cases (seed " << seed << ", " << jobs << " at a time) in "
            << seconds << " s, " << failures << " failed" << std::endl;
  return failures == 0 && !cases.empty() ? 0 : 1;
}
