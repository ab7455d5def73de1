// tltl_fuzz_replay: a standalone driver for the front-end fuzz target that works with any
// compiler (the ctest `fuzz_replay`). It runs every file of the seed corpus, then a bounded,
// seeded mutation loop over it: byte flips, inserts, deletions, duplicated slices, splices
// between corpus files, and tokens of the language from the libFuzzer dictionary. The same
// seed gives the same inputs on every machine. A crash or a sanitizer report kills the
// process (the test fails) after the offending input has been written to a file.
//
//   tltl_fuzz_replay [--seed=N] [--iterations=N] [--max-len=N] [--dict=FILE]
//                    [--artifact-prefix=PREFIX] [--max-seconds=S] PATH...
//
// Every PATH is a file or a directory of files. With --iterations=0 it only runs the given
// files, which is how a reproducer is replayed: `tltl_fuzz_replay crash-file`.
#include <algorithm>
#include <cctype>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <time.h>
#include <unistd.h>

// With AddressSanitizer its handlers report the crash; a death callback saves the input.
#if defined(__SANITIZE_ADDRESS__)
#define TLTL_FUZZ_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TLTL_FUZZ_ASAN 1
#endif
#endif
#ifdef TLTL_FUZZ_ASAN
#include <sanitizer/common_interface_defs.h>
#endif

#include "fuzz_frontend.h"

namespace {

using Bytes = std::string;

// ---- the input being run, for crash reports ----------------------------------------------

// The current input and where to save it when the process dies; read from signal handlers
// and the sanitizer death callback, so only plain buffers and async-signal-safe calls.
char g_artifact_path[4096] = "crash-replay";
char g_current_label[256] = "";
const char* g_current_data = nullptr;
std::size_t g_current_size = 0;
volatile std::sig_atomic_t g_saving = 0;

void WriteAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    ssize_t n = write(fd, data, size);
    if (n <= 0) return;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

void WriteMessage(const char* text) { WriteAll(2, text, std::strlen(text)); }

// Saves the current input to g_artifact_path (once).
void SaveCurrentInput() {
  if (g_saving || !g_current_data) return;
  g_saving = 1;
  int fd = open(g_artifact_path, O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd >= 0) {
    WriteAll(fd, g_current_data, g_current_size);
    close(fd);
    WriteMessage("fuzz replay: crash on ");
    WriteMessage(g_current_label);
    WriteMessage("; the input was written to ");
    WriteMessage(g_artifact_path);
    WriteMessage("\n");
  }
}

extern "C" void OnDeadlySignal(int sig) {
  SaveCurrentInput();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

#ifdef TLTL_FUZZ_ASAN
extern "C" void OnSanitizerDeath() { SaveCurrentInput(); }

// ASan reports SEGV, FPE, BUS and ILL itself (and then calls the death callback); abort()
// from a broken invariant is left to us.
void InstallCrashHandlers() {
  std::signal(SIGABRT, OnDeadlySignal);
  __sanitizer_set_death_callback(OnSanitizerDeath);
}
#else
// On an alternate stack, so that a stack overflow can be reported too.
void InstallCrashHandlers() {
  static std::vector<char> alt_stack(1 << 16);
  stack_t ss = {};
  ss.ss_sp = alt_stack.data();
  ss.ss_size = alt_stack.size();
  sigaltstack(&ss, nullptr);
  struct sigaction sa = {};
  sa.sa_handler = OnDeadlySignal;
  sa.sa_flags = SA_ONSTACK | SA_RESETHAND;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGILL}) sigaction(sig, &sa, nullptr);
}
#endif

// ---- deterministic randomness ----------------------------------------------------------

// SplitMix64: the same sequence everywhere (std:: distributions differ between libraries).
// Callers draw at most one number per full expression: the order in which function
// arguments are evaluated differs between compilers, and the mutants must not.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, n); n > 0.
  std::size_t Below(std::size_t n) { return static_cast<std::size_t>(Next() % n); }
  bool OneIn(std::size_t n) { return Below(n) == 0; }

 private:
  std::uint64_t state_;
};

// ---- dictionary ------------------------------------------------------------------------

// Reads a libFuzzer dictionary: lines `name="value"` or `"value"`, `#` comments, with the
// escapes \\ \" and \xNN inside the quotes.
bool ReadDictionary(const std::string& path, std::vector<Bytes>& out) {
  std::ifstream in(path);
  if (!in) return false;
  std::string line;
  while (std::getline(in, line)) {
    std::size_t q = line.find('"');
    std::size_t first = line.find_first_not_of(" \t");
    if (q == std::string::npos || first == std::string::npos || line[first] == '#') continue;
    std::size_t last = line.rfind('"');
    if (last <= q) continue;
    Bytes value;
    for (std::size_t i = q + 1; i < last; ++i) {
      if (line[i] == '\\' && i + 1 < last) {
        char c = line[++i];
        if (c == 'x' && i + 2 < last) {
          value += static_cast<char>(std::stoi(line.substr(i + 1, 2), nullptr, 16));
          i += 2;
        } else {
          value += c;
        }
      } else {
        value += line[i];
      }
    }
    if (!value.empty()) out.push_back(value);
  }
  return true;
}

// Tokens that stress the parser's and the analyzer's limits, on top of the dictionary.
std::vector<Bytes> StressTokens() {
  std::vector<Bytes> t = {"1e308",
                          "-1e308",
                          "1e309",
                          "1e-400",
                          "0",
                          "-1",
                          "0.0",
                          ".5",
                          "5e-324",
                          "4294967296",
                          "18446744073709551616",
                          "99999999999999999999999999",
                          "1000000000",
                          "1000000001",
                          "65536",
                          "65537",
                          "[0,0]",
                          "[0,1000000000]",
                          "[5,2]",
                          "[1e9,1e9]",
                          " scale 0",
                          " scale 1e-300",
                          " scale 1e308",
                          "\n%%\n",
                          "\n%%\nq[0],q[1],q[2],x\n1,2,3,4\n",
                          "\x00",
                          "\xff",
                          "\r\n",
                          "\t",
                          "#",
                          "__",
                          "_x"};
  for (int n : {8, 40, 127, 129, 300}) {
    t.push_back(Bytes(static_cast<std::size_t>(n), '('));
    t.push_back(Bytes(static_cast<std::size_t>(n), '!'));
    t.push_back(Bytes(static_cast<std::size_t>(n), '-'));
    t.push_back(Bytes(static_cast<std::size_t>(n), '['));
  }
  for (const char* unit : {"X ", "F ", "G[0,1] ", "! x < 1 U ", "x < 1 && ", "x + ", "v[0]"}) {
    Bytes s;
    for (int i = 0; i < 200; ++i) s += unit;
    t.push_back(s);
  }
  return t;
}

// ---- mutations -------------------------------------------------------------------------

class Mutator {
 public:
  Mutator(std::uint64_t seed, const std::vector<Bytes>& corpus, std::vector<Bytes> tokens,
          std::size_t max_len)
      : rng_(seed), corpus_(corpus), tokens_(std::move(tokens)), max_len_(max_len) {}

  // A mutant of a corpus entry (or of an earlier mutant that compiled): 1 to 8 stacked
  // mutations, capped at max_len bytes.
  Bytes Mutate(const std::vector<Bytes>& compiled) {
    const Bytes& base = !compiled.empty() && rng_.OneIn(3) ? compiled[rng_.Below(compiled.size())]
                                                           : corpus_[rng_.Below(corpus_.size())];
    Bytes s = base;
    std::size_t count = 1 + rng_.Below(rng_.OneIn(4) ? 8 : 3);
    for (std::size_t i = 0; i < count; ++i) MutateOnce(s);
    if (s.size() > max_len_) s.resize(max_len_);
    return s;
  }

 private:
  std::size_t Pos(const Bytes& s) { return rng_.Below(s.size() + 1); }

  // Moves a position to the start of the token it is in, so inserts mostly keep tokens whole.
  std::size_t TokenBoundary(const Bytes& s, std::size_t pos) {
    auto word = [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.';
    };
    while (pos > 0 && pos < s.size() && word(s[pos]) && word(s[pos - 1])) --pos;
    return pos;
  }

  const Bytes& Token() { return tokens_[rng_.Below(tokens_.size())]; }

  void MutateOnce(Bytes& s) {
    switch (rng_.Below(12)) {
      case 0:  // flip a bit
        if (!s.empty()) {
          std::size_t at = rng_.Below(s.size());
          s[at] ^= static_cast<char>(1u << rng_.Below(8));
        }
        break;
      case 1:  // overwrite a byte: printable most of the time
        if (!s.empty()) {
          std::size_t at = rng_.Below(s.size());
          s[at] = rng_.OneIn(8) ? static_cast<char>(rng_.Below(256))
                                : static_cast<char>(0x20 + rng_.Below(95));
        }
        break;
      case 2: {  // insert a byte
        std::size_t at = Pos(s);
        s.insert(at, 1, static_cast<char>(rng_.OneIn(4) ? rng_.Below(256) : 0x20 + rng_.Below(95)));
        break;
      }
      case 3:  // delete a range
        if (!s.empty()) {
          std::size_t at = rng_.Below(s.size());
          s.erase(at, 1 + rng_.Below(std::min<std::size_t>(s.size() - at, 16)));
        }
        break;
      case 4:  // duplicate a slice somewhere else
        if (!s.empty()) {
          std::size_t at = rng_.Below(s.size());
          Bytes slice = s.substr(at, 1 + rng_.Below(std::min<std::size_t>(s.size() - at, 64)));
          std::size_t copies = rng_.OneIn(8) ? 1 + rng_.Below(32) : 1;
          for (std::size_t c = 0; c < copies && s.size() < 2 * max_len_; ++c) {
            s.insert(Pos(s), slice);
          }
        }
        break;
      case 5: {  // splice: a prefix of this input with a suffix of another corpus file
        const Bytes& other = corpus_[rng_.Below(corpus_.size())];
        std::size_t cut = Pos(s);
        s = s.substr(0, cut) + other.substr(rng_.Below(other.size() + 1));
        break;
      }
      case 6: {  // insert a slice of another corpus file
        const Bytes& other = corpus_[rng_.Below(corpus_.size())];
        if (!other.empty()) {
          std::size_t at = rng_.Below(other.size());
          Bytes slice = other.substr(at, 1 + rng_.Below(other.size() - at));
          s.insert(Pos(s), slice);
        }
        break;
      }
      case 7:  // insert a dictionary token at a token boundary, often padded with spaces
      case 8: {
        Bytes token = Token();
        if (rng_.OneIn(2)) token = " " + token + " ";
        s.insert(TokenBoundary(s, Pos(s)), token);
        break;
      }
      case 9: {  // replace a word or number with a dictionary token
        if (s.empty()) break;
        std::size_t begin = TokenBoundary(s, rng_.Below(s.size()));
        std::size_t end = begin;
        while (end < s.size() && (std::isalnum(static_cast<unsigned char>(s[end])) ||
                                  s[end] == '_' || s[end] == '.')) {
          ++end;
        }
        s.replace(begin, std::max<std::size_t>(end - begin, 1), Token());
        break;
      }
      case 10: {  // deep nesting: a run of an opening token, sometimes closed again
        static constexpr std::string_view kOpeners[] = {"(",    "!",       "-",  "[",   "X ",
                                                        "not ", "F[0,2] ", "G ", "abs("};
        std::string_view open = kOpeners[rng_.Below(std::size(kOpeners))];
        std::size_t depth = 1 + rng_.Below(rng_.OneIn(4) ? 400 : 40);
        std::size_t at = TokenBoundary(s, Pos(s));
        Bytes run;
        for (std::size_t i = 0; i < depth && run.size() < max_len_; ++i) run += open;
        s.insert(at, run);
        if (open.back() == '(' || open == "[") {
          std::size_t close = std::min(s.size(), at + run.size() + rng_.Below(16));
          s.insert(close, Bytes(depth, open == "[" ? ']' : ')'));
        }
        break;
      }
      default: {  // swap two slices' order by moving one
        if (s.size() < 2) break;
        std::size_t at = rng_.Below(s.size());
        std::size_t len = 1 + rng_.Below(std::min<std::size_t>(s.size() - at, 32));
        Bytes slice = s.substr(at, len);
        s.erase(at, len);
        s.insert(Pos(s), slice);
        break;
      }
    }
  }

  Rng rng_;
  const std::vector<Bytes>& corpus_;
  std::vector<Bytes> tokens_;
  std::size_t max_len_;
};

// ---- driver ----------------------------------------------------------------------------

// CPU seconds used by the process: unlike wall time it does not grow when the machine is
// busy (CI runs tests in parallel), so the hang limit does not make the test flaky.
double CpuSeconds() {
  timespec ts = {};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

struct Options {
  std::uint64_t seed = 20240611;
  std::size_t iterations = 0;
  std::size_t max_len = 2048;
  std::string dict;
  std::string artifact_prefix = "./";
  double max_seconds = 0;  // per input; 0: no limit
  std::vector<std::string> paths;
};

bool ParseOptions(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i];
    auto value = [&](std::string_view flag, std::string& out) {
      if (arg.substr(0, flag.size()) != flag) return false;
      out = std::string(arg.substr(flag.size()));
      return true;
    };
    std::string v;
    try {
      if (value("--seed=", v)) {
        o.seed = std::stoull(v);
      } else if (value("--iterations=", v)) {
        o.iterations = std::stoull(v);
      } else if (value("--max-len=", v)) {
        o.max_len = std::max<std::size_t>(1, std::stoull(v));
      } else if (value("--dict=", v)) {
        o.dict = v;
      } else if (value("--artifact-prefix=", v)) {
        o.artifact_prefix = v;
      } else if (value("--max-seconds=", v)) {
        o.max_seconds = std::stod(v);
      } else if (arg.substr(0, 2) == "--") {
        std::fprintf(stderr, "fuzz replay: unknown option %s\n", argv[i]);
        return false;
      } else {
        o.paths.emplace_back(arg);
      }
    } catch (const std::exception&) {
      std::fprintf(stderr, "fuzz replay: bad value in %s\n", argv[i]);
      return false;
    }
  }
  return true;
}

// The files named by `paths` (directories expanded, sorted, hidden files skipped).
bool LoadInputs(const std::vector<std::string>& paths, std::vector<std::string>& names,
                std::vector<Bytes>& inputs) {
  namespace fs = std::filesystem;
  for (const std::string& p : paths) {
    std::vector<fs::path> files;
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      for (const auto& entry : fs::directory_iterator(p, ec)) {
        if (entry.is_regular_file() && entry.path().filename().string()[0] != '.') {
          files.push_back(entry.path());
        }
      }
      std::sort(files.begin(), files.end());
    } else {
      files.emplace_back(p);
    }
    for (const fs::path& f : files) {
      std::ifstream in(f, std::ios::binary);
      if (!in) {
        std::fprintf(stderr, "fuzz replay: cannot read %s\n", f.c_str());
        return false;
      }
      names.push_back(f.string());
      inputs.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
  }
  return true;
}

class Runner {
 public:
  explicit Runner(const Options& o) : o_(o) {}

  // Runs one input (of any size when `uncapped`); `failed` when it threw or was slow: took
  // more than --max-seconds of CPU time twice in a row.
  tltl::fuzz::Outcome Run(const Bytes& input, const std::string& label, bool uncapped,
                          bool& failed) {
    std::snprintf(g_current_label, sizeof g_current_label, "%s", label.c_str());
    g_current_data = input.data();
    g_current_size = input.size();
    tltl::fuzz::Outcome outcome = tltl::fuzz::Outcome::kSkipped;
    failed = false;
    double seconds = 0;
    for (int attempt = 0; attempt < 2; ++attempt) {
      double start = CpuSeconds();
      try {
        outcome = tltl::fuzz::RunFrontendInput(reinterpret_cast<const std::uint8_t*>(input.data()),
                                               input.size(),
                                               uncapped ? input.size() : tltl::fuzz::kMaxInputSize);
      } catch (const std::exception& e) {
        Report(input, label, std::string("uncaught exception: ") + e.what());
        failed = true;
        ++crashes_;
      } catch (...) {
        Report(input, label, "uncaught exception");
        failed = true;
        ++crashes_;
      }
      seconds = CpuSeconds() - start;
      if (failed || o_.max_seconds <= 0 || seconds <= o_.max_seconds) break;
    }
    last_seconds_ = seconds;
    if (seconds > slowest_) {
      slowest_ = seconds;
      slowest_label_ = label;
      slowest_input_ = input;
    }
    if (!failed && o_.max_seconds > 0 && seconds > o_.max_seconds) {
      Report(input, label,
             "hang: took " + std::to_string(seconds) +
                 " s, more than --max-seconds=" + std::to_string(o_.max_seconds) + ", twice");
      failed = true;
      ++hangs_;
    }
    g_current_data = nullptr;
    ++runs_;
    ++counts_[static_cast<int>(outcome)];
    return outcome;
  }

  std::size_t runs() const { return runs_; }
  std::size_t failures() const { return crashes_ + hangs_; }
  std::size_t crashes() const { return crashes_; }
  std::size_t hangs() const { return hangs_; }
  std::size_t count(tltl::fuzz::Outcome o) const { return counts_[static_cast<int>(o)]; }
  double last_seconds() const { return last_seconds_; }

  // CPU seconds one more run of `input` takes (not counted as an input).
  static double Time(const Bytes& input) {
    double start = CpuSeconds();
    tltl::fuzz::RunFrontendInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size(),
                                 input.size());
    return CpuSeconds() - start;
  }
  double slowest() const { return slowest_; }
  const std::string& slowest_label() const { return slowest_label_; }
  const Bytes& slowest_input() const { return slowest_input_; }

 private:
  void Report(const Bytes& input, const std::string& label, const std::string& what) {
    std::string path = o_.artifact_prefix + "failure-" + std::to_string(failures());
    std::ofstream(path, std::ios::binary) << input;
    std::fprintf(stderr, "fuzz replay: %s: %s (input of %zu bytes written to %s)\n", label.c_str(),
                 what.c_str(), input.size(), path.c_str());
  }

  const Options& o_;
  std::size_t runs_ = 0, crashes_ = 0, hangs_ = 0;
  std::size_t counts_[4] = {0, 0, 0, 0};
  double last_seconds_ = 0;
  double slowest_ = 0;
  std::string slowest_label_;
  Bytes slowest_input_;
};

}  // namespace

int main(int argc, char** argv) {
  Options o;
  if (!ParseOptions(argc, argv, o) || o.paths.empty()) {
    std::fprintf(stderr,
                 "usage: %s [--seed=N] [--iterations=N] [--max-len=N] [--dict=FILE] "
                 "[--artifact-prefix=PREFIX] [--max-seconds=S] PATH...\n",
                 argv[0]);
    return 2;
  }
  std::vector<std::string> names;
  std::vector<Bytes> corpus;
  if (!LoadInputs(o.paths, names, corpus)) return 2;
  if (corpus.empty()) {
    std::fprintf(stderr, "fuzz replay: no inputs\n");
    return 2;
  }
  std::vector<Bytes> tokens;
  if (!o.dict.empty() && !ReadDictionary(o.dict, tokens)) {
    std::fprintf(stderr, "fuzz replay: cannot read the dictionary %s\n", o.dict.c_str());
    return 2;
  }
  for (Bytes& t : StressTokens()) tokens.push_back(std::move(t));

  std::snprintf(g_artifact_path, sizeof g_artifact_path, "%scrash-replay",
                o.artifact_prefix.c_str());
  InstallCrashHandlers();
  std::printf("fuzz replay: seed %llu, %zu corpus files, %zu iterations, max_len %zu, %zu tokens\n",
              static_cast<unsigned long long>(o.seed), corpus.size(), o.iterations, o.max_len,
              tokens.size());
  std::fflush(stdout);

  // A warm-up run, so that one-time costs (page faults, lazy initialization) do not land on
  // the first corpus file and make its timing, and with it the mutation loop, vary.
  static constexpr char kWarmUp[] = "state x in [0, 1]\nformula f = F x > 0.5\n%%\nx\n0.1\n";
  tltl::fuzz::RunFrontendInput(reinterpret_cast<const std::uint8_t*>(kWarmUp), sizeof kWarmUp - 1);

  Runner runner(o);
  auto start = std::chrono::steady_clock::now();
  // (a) every corpus file as it is, whatever its size (reproducers included: they are what
  // must keep passing). Files that fail, or are slow by design (a spec at the expansion
  // limit), are not mutated: their mutants would eat the time budget and come close to the
  // hang limit.
  // A fortieth of the hang limit: 25 ms in release builds, 100 ms under ASan, where seeds
  // take about 1 ms and 20 ms.
  const double slow_seed_seconds = o.max_seconds > 0 ? o.max_seconds / 40 : 0.1;
  std::vector<Bytes> bases, compiled;
  for (std::size_t i = 0; i < corpus.size(); ++i) {
    bool failed;
    tltl::fuzz::Outcome outcome = runner.Run(corpus[i], names[i], /*uncapped=*/true, failed);
    if (failed) continue;
    // Timed again when slow, to be sure: the decision changes the mutants.
    double seconds = runner.last_seconds();
    if (seconds > slow_seed_seconds) seconds = std::min(seconds, Runner::Time(corpus[i]));
    if (seconds > slow_seed_seconds) {
      std::printf("fuzz replay: not mutating %s (%.2f CPU s)\n", names[i].c_str(), seconds);
      continue;
    }
    bases.push_back(corpus[i]);
    if (outcome == tltl::fuzz::Outcome::kCompiled || outcome == tltl::fuzz::Outcome::kInterpreted) {
      compiled.push_back(corpus[i]);
    }
  }
  // (b) the seeded mutation loop. Mutants that compile join a bounded pool of bases, so the
  // loop also reaches the summary, the interpreter and the CSV reader from valid specs. It
  // stops early after a few failures (a slow pattern tends to repeat).
  constexpr std::size_t kPoolSize = 512;
  constexpr std::size_t kMaxFailures = 5;
  std::size_t mutants = 0;
  Mutator mutator(o.seed, bases, tokens, o.max_len);
  for (std::size_t i = 0; i < o.iterations && !bases.empty(); ++i, ++mutants) {
    if (runner.failures() >= kMaxFailures) {
      std::printf("fuzz replay: stopping after %zu failures\n", runner.failures());
      break;
    }
    Bytes input = mutator.Mutate(compiled);
    bool failed;
    tltl::fuzz::Outcome outcome =
        runner.Run(input, "mutant " + std::to_string(i), /*uncapped=*/false, failed);
    if (!failed && (outcome == tltl::fuzz::Outcome::kCompiled ||
                    outcome == tltl::fuzz::Outcome::kInterpreted)) {
      if (compiled.size() < kPoolSize) {
        compiled.push_back(std::move(input));
      } else {
        compiled[i % kPoolSize] = std::move(input);
      }
    }
  }
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "fuzz replay: %zu inputs, %zu crashes, %zu hangs (%zu corpus files, %zu mutants; %zu "
      "rejected, %zu compiled, %zu interpreted, %zu skipped; %.1f s, slowest %.3f CPU s: %s, %zu "
      "bytes)\n",
      runner.runs(), runner.crashes(), runner.hangs(), corpus.size(), mutants,
      runner.count(tltl::fuzz::Outcome::kRejected), runner.count(tltl::fuzz::Outcome::kCompiled),
      runner.count(tltl::fuzz::Outcome::kInterpreted), runner.count(tltl::fuzz::Outcome::kSkipped),
      seconds, runner.slowest(), runner.slowest_label().c_str(), runner.slowest_input().size());
  // The slowest input, for looking into what makes the front end slow.
  std::ofstream(o.artifact_prefix + "slowest-input", std::ios::binary) << runner.slowest_input();
  return runner.failures() == 0 ? 0 : 1;
}
