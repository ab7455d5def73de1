// The front-end fuzz target: compiles the input bytes as a spec and renders the diagnostics;
// when the spec compiles it also prints the summary, runs the reference interpreter on a
// small trajectory derived from the bytes (every formula, every window) and reads two CSV
// trajectories (one synthesized from that trajectory, one taken from the input) and the
// input's CSV part as a .npy file (behind the magic and a version). Built into the libFuzzer
// binary tltl_fuzz_frontend and into the replay driver tltl_fuzz_replay.
#include "fuzz_frontend.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "diagnostics.h"
#include "frontend.h"
#include "interpreter.h"
#include "model.h"
#include "npy_reader.h"
#include "summary.h"
#include "trajectory_csv.h"

namespace tltl::fuzz {

namespace {

// Limits on what the interpreter is run on, so that one input stays cheap: the trajectory
// has state_dim columns and the interpreter's cost grows with both graphs.
constexpr std::uint32_t kInterpMaxStateDim = 256;
constexpr std::size_t kInterpMaxScalarNodes = 1 << 16;
constexpr std::size_t kInterpMaxFormulaNodes = 1 << 14;
constexpr std::size_t kInterpMaxRows = 6;

// Finite values a state component may take besides the ones scaled into its bounds.
constexpr double kInteresting[] = {0.0,   -0.0, 1.0,   -1.0,   0.5, 2.0,    -3.5,   1e-3,
                                   100.0, -1e6, 1e308, -1e308, 0.2, 5e-324, 3.1416, -2.0};

// Stops the run with a message: a broken invariant is a crash for the fuzzer.
[[noreturn]] void Fail(const std::string& what) {
  std::fprintf(stderr, "tltl fuzz invariant broken: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

std::uint64_t Fnv1a(const std::uint8_t* data, std::size_t size) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < size; ++i) {
    h ^= data[i];
    h *= 1099511628211ull;
  }
  return h;
}

// The bounds of state component i, if its field declares them.
const Field* FieldOf(const Model& model, std::uint32_t i) {
  for (const Field& f : model.fields) {
    if (i >= f.offset && i < f.offset + f.size) return &f;
  }
  return nullptr;
}

// rows x state_dim finite values picked by the input bytes: 0 or 1 for a Boolean field,
// inside the declared bounds for most other components, an interesting value for the rest.
std::vector<double> MakeStates(const Model& model, const std::uint8_t* data, std::size_t size,
                               std::uint64_t hash, std::size_t rows) {
  std::vector<double> states;
  std::size_t k = static_cast<std::size_t>(hash >> 8);
  for (std::size_t t = 0; t < rows; ++t) {
    for (std::uint32_t i = 0; i < model.state_dim; ++i, ++k) {
      std::uint8_t b = size > 0 ? data[k % size] : 0;
      const Field* f = FieldOf(model, i);
      double v;
      if (f && f->boolean) {
        v = b % 2;
      } else if (f && f->has_bounds && b % 4 != 0) {
        double w = static_cast<double>(b) / 255.0;
        v = f->lo * (1 - w) + f->hi * w;
        if (!std::isfinite(v)) v = f->lo;
      } else {
        v = kInteresting[b % (sizeof kInteresting / sizeof kInteresting[0])];
      }
      states.push_back(v);
    }
  }
  return states;
}

// The states as CSV the way a user would write it: an optional header, padded cells.
std::string ToCsv(const Model& model, const std::vector<double>& states, std::size_t rows,
                  bool header) {
  std::string csv;
  if (header) {
    for (std::uint32_t i = 0; i < model.state_dim; ++i) {
      csv += (i ? "," : "") + model.ComponentName(i);
    }
    csv += "\n";
  }
  for (std::size_t t = 0; t < rows; ++t) {
    for (std::uint32_t i = 0; i < model.state_dim; ++i) {
      csv += (i ? ", " : "") + FormatNumber(states[t * model.state_dim + i]);
    }
    csv += t % 2 ? "\r\n" : "\n";
  }
  return csv;
}

void RunInterpreter(const Model& model, const std::vector<double>& states, std::size_t rows) {
  Interpreter interp(model, states.data(), rows);
  for (const FormulaDef& f : model.outputs) {
    volatile double whole = interp.Robustness(f.root);
    (void)whole;
    for (std::size_t a = 0; a < rows; ++a) {
      for (std::size_t e = a; e < rows; ++e) {
        volatile double window = interp.Robustness(f.root, a, e);
        (void)window;
      }
    }
  }
  for (std::size_t atom = 0; atom < model.atoms.size(); ++atom) {
    for (std::size_t t = 0; t < rows; ++t) {
      volatile double v = interp.AtomValue(static_cast<NodeId>(atom), t);
      (void)v;
    }
  }
  Interpreter empty(model, states.data(), 0);
  for (const FormulaDef& f : model.outputs) {
    if (!std::isnan(empty.Robustness(f.root))) Fail("robustness of an empty trajectory is not NaN");
  }
}

// Reads back a CSV of `states`, with and without the header row that names the components:
// it must give exactly the same numbers.
void CheckCsvRoundTrip(const Model& model, const std::vector<double>& states, std::size_t rows) {
  for (bool header : {false, true}) {
    std::string csv = ToCsv(model, states, rows, header);
    Trajectory traj;
    std::string error;
    if (!ParseTrajectoryCsv("fuzz.csv", csv, model, traj, error)) {
      Fail("a CSV of finite numbers was rejected: " + error + "\n" + csv);
    }
    if (traj.rows != rows || traj.states.size() != states.size()) {
      Fail("the CSV reader returned the wrong number of rows");
    }
    for (std::size_t i = 0; i < states.size(); ++i) {
      if (traj.states[i] != states[i] || std::signbit(traj.states[i]) != std::signbit(states[i])) {
        Fail("the CSV reader changed a value: " + FormatNumber(states[i]) + " read as " +
             FormatNumber(traj.states[i]));
      }
    }
  }
}

}  // namespace

Outcome RunFrontendInput(const std::uint8_t* data, std::size_t size, std::size_t max_size) {
  if (size > max_size) return Outcome::kSkipped;
  std::string_view input(reinterpret_cast<const char*>(data), size);
  std::size_t sep = input.find(kCsvSeparator);
  std::string_view spec_text = sep == std::string_view::npos ? input : input.substr(0, sep);
  std::string_view csv_text = sep == std::string_view::npos
                                  ? input.substr(size / 2)
                                  : input.substr(sep + sizeof kCsvSeparator - 1);

  // The spec name the command line derives from a path; the input's first bytes as one.
  volatile std::size_t name_size = DefaultSpecName(input.substr(0, 64)).size();
  (void)name_size;

  SourceFile file("fuzz.tltl", std::string(spec_text));
  Diagnostics diags(file);
  Model model;
  bool ok = CompileSpec(file, diags, model);
  std::string rendered = diags.Render();
  if (ok == diags.has_errors()) Fail("CompileSpec's result disagrees with the diagnostics");
  if (!ok) {
    if (rendered.empty()) Fail("a rejected spec rendered no diagnostics");
    return Outcome::kRejected;
  }

  std::string summary = Summarize(model);
  if (summary.empty()) Fail("empty summary");

  // The CSV reader on the input's own CSV part, against this spec's layout.
  Trajectory traj;
  std::string error;
  if (!ParseTrajectoryCsv("fuzz.csv", std::string(csv_text), model, traj, error)) {
    if (error.empty()) Fail("the CSV reader failed without a message");
  } else if (traj.states.size() != traj.rows * model.state_dim) {
    Fail("the CSV reader returned a ragged trajectory");
  }
  // The .npy reader on the same bytes behind its magic and a version, so that the header
  // parser and the shape checks see arbitrary text.
  for (const char* preamble : {"\x93NUMPY\x01", "\x93NUMPY\x02", "\x93NUMPY\x03"}) {
    std::string npy = std::string(preamble) + '\0' + std::string(csv_text);
    Trajectory array;
    std::string npy_error;
    if (!ParseNpy("fuzz.npy", npy, model, array, npy_error)) {
      if (npy_error.empty()) Fail("the .npy reader failed without a message");
    } else if (array.states.size() != array.rows * model.state_dim || array.rows == 0) {
      Fail("the .npy reader returned a ragged trajectory");
    }
  }

  if (model.state_dim == 0 || model.state_dim > kInterpMaxStateDim ||
      model.arith.nodes().size() > kInterpMaxScalarNodes ||
      model.formulas.nodes().size() > kInterpMaxFormulaNodes) {
    return Outcome::kCompiled;
  }
  std::uint64_t hash = Fnv1a(data, size);
  std::size_t rows = 1 + static_cast<std::size_t>(hash % kInterpMaxRows);
  std::vector<double> states = MakeStates(model, data, size, hash, rows);
  CheckCsvRoundTrip(model, states, rows);
  if (!traj.states.empty() && traj.rows <= kInterpMaxRows) {
    RunInterpreter(model, traj.states, traj.rows);
  }
  if (model.outputs.empty()) return Outcome::kCompiled;
  RunInterpreter(model, states, rows);
  return Outcome::kInterpreted;
}

}  // namespace tltl::fuzz

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tltl::fuzz::RunFrontendInput(data, size);
  return 0;
}
