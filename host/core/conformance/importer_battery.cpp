// The importer contract: bad files (missing, empty, garbage, truncated) give
// a clean adit::Error naming the file, never a crash, a hang or another
// exception type; valid files read the same twice, with valid indices and
// finite coordinates. A DatasetImporter (SDK 2.2) is read both ways, on
// the dataset samples (sensors, rays, grid points). Every read runs in a child process (run_isolated), so
// a crashing importer fails its check instead of ending the run.
#include "core/conformance/battery.h"
#include "core/conformance/dataset_checks.h"
#include "core/conformance/imported_data_checks.h"
#include "core/conformance/importer_samples.h"
#include "core/conformance/isolated_call.h"
#include "core/plugins/parameter_parsing.h"

#include <adit/dataset_importer.h>
#include <adit/importer.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <random>

namespace fs = std::filesystem;

namespace adit::core::conformance {
namespace {

constexpr int kReadTimeoutSeconds = 30;  // generous: inputs are a few kB

struct Input {
  std::string label;
  std::string path;
};

void write_file(const std::string& path, const std::string& contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  if (!out) throw Error("cannot write " + path);
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Fixed seeds: the same garbage on every run and machine.
std::string random_bytes(std::size_t size, unsigned seed) {
  std::mt19937 generator(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  std::string bytes(size, '\0');
  for (char& c : bytes) c = static_cast<char>(byte(generator));
  return bytes;
}

std::string random_text(std::size_t lines, unsigned seed) {
  static const char* const words[] = {"v", "f", "solid", "facet", "0", "SECTION", "-1e308", "nan", "3",
                                      "vertex", "OFF", "1.5", "//", "#", "999999999", "endsolid", "x"};
  std::mt19937 generator(seed);
  std::uniform_int_distribution<std::size_t> pick(0, std::size(words) - 1);
  std::uniform_int_distribution<int> count(1, 6);
  std::string text;
  for (std::size_t i = 0; i < lines; ++i) {
    for (int k = count(generator); k > 0; --k) text += std::string(words[pick(generator)]) + " ";
    text += "\n";
  }
  return text;
}

// What a read ended in, computed in the child process.
enum class Verdict { Data, AditError, OtherException };

struct ReadOutcome {
  Verdict verdict = Verdict::Data;
  std::string message;  // the error's message, or find_problem's result
  std::size_t entities = 0;
};

ReadOutcome read_once(const Importer& importer, const std::string& path, const ParamValues& params) {
  ReadOutcome outcome;
  try {
    SilentProgress progress;
    ImportedData data = importer.read(path, params, progress);
    outcome.message = find_problem(data);
    outcome.entities = entity_count(data);
    if (const auto* full = dynamic_cast<const DatasetImporter*>(&importer)) {
      // Both ways must agree on whether the file is valid; then read_dataset's
      // data must be valid too.
      ImportedDataset dataset = full->read_dataset(path, params, progress);
      if (outcome.message.empty()) outcome.message = find_problem(dataset);
      if (outcome.message.empty() && entity_count(dataset) == 0 && outcome.entities > 0)
        outcome.message = "read_dataset returned nothing where read returned " + std::to_string(outcome.entities) +
                          " entities";
      outcome.entities = std::max(outcome.entities, entity_count(dataset));
    }
  } catch (const Error& e) {
    outcome.verdict = Verdict::AditError;
    outcome.message = e.what();
  } catch (const std::exception& e) {
    outcome.verdict = Verdict::OtherException;
    outcome.message = e.what();
  }
  return outcome;
}

// Encodes a ReadOutcome as text across the process boundary: "D|E|X", the
// entity count, a newline, then the message.
std::string encode(const ReadOutcome& o) {
  const char tag = o.verdict == Verdict::Data ? 'D' : o.verdict == Verdict::AditError ? 'E' : 'X';
  return std::string(1, tag) + std::to_string(o.entities) + "\n" + o.message;
}

ReadOutcome decode(const std::string& text) {
  ReadOutcome o;
  o.verdict = text[0] == 'D' ? Verdict::Data : text[0] == 'E' ? Verdict::AditError : Verdict::OtherException;
  const std::size_t newline = text.find('\n');
  o.entities = std::stoul(text.substr(1, newline - 1));
  o.message = text.substr(newline + 1);
  return o;
}

class ImporterBattery {
 public:
  ImporterBattery(std::shared_ptr<Importer> importer, const BatteryContext& context, Report& report)
      : importer_(std::move(importer)), context_(context), report_(report),
        params_(default_values(importer_->parameters())) {}

  void run() {
    std::vector<std::string> extensions = importer_->extensions();
    const bool well_formed = !extensions.empty() &&
                             std::all_of(extensions.begin(), extensions.end(), [](const std::string& e) {
                               return e.size() > 1 && e[0] == '.' &&
                                      std::none_of(e.begin(), e.end(), [](unsigned char c) { return std::isupper(c); });
                             });
    report_.expect(well_formed, "importer: lists lower-case extensions with the dot",
                   extensions.empty() ? "no extensions" : "got '" + extensions.front() + "'...");
    if (extensions.empty()) return;
    for (const std::string& extension : extensions) run_for_extension(extension);
  }

 private:
  // Runs one read in a child; a crash or hang becomes a failed check.
  bool isolated_read(const std::string& path, const std::string& check, ReadOutcome& outcome) {
    IsolatedOutcome isolated = run_isolated(
        [&] { return encode(read_once(*importer_, path, params_)); }, kReadTimeoutSeconds);
    if (isolated.status != IsolatedOutcome::Status::Finished) {
      report_.fail(check, "the importer " + isolated.text + " reading " + path);
      return false;
    }
    outcome = decode(isolated.text);
    return true;
  }

  // Bad input must give adit::Error whose message names the file.
  void expect_clean_error(const std::string& path, const std::string& check) {
    ReadOutcome o;
    if (!isolated_read(path, check, o)) return;
    const std::string file_name = fs::path(path).filename().string();
    if (o.verdict == Verdict::OtherException)
      report_.fail(check, "threw a non-Adit exception: " + o.message);
    else if (o.verdict == Verdict::Data)
      report_.fail(check, "read it without an error (" + std::to_string(o.entities) + " entities)");
    else
      report_.expect(o.message.find(file_name) != std::string::npos, check,
                     "the message does not name the file " + file_name + ": \"" + o.message + "\"");
  }

  // Damaged input may still read (a truncated OBJ is often valid) but then
  // the data must be valid; otherwise adit::Error.
  void expect_error_or_valid(const std::string& path, const std::string& check) {
    ReadOutcome o;
    if (!isolated_read(path, check, o)) return;
    if (o.verdict == Verdict::OtherException)
      report_.fail(check, "threw a non-Adit exception: " + o.message);
    else if (o.verdict == Verdict::Data)
      report_.expect(o.message.empty(), check, "returned invalid data: " + o.message);
    else
      report_.pass(check);
  }

  std::string work_path(const std::string& stem, const std::string& extension) {
    return (fs::path(context_.work_dir) / (stem + extension)).string();
  }

  void run_for_extension(const std::string& extension) {
    const std::string prefix = "importer " + extension + ": ";
    expect_clean_error(work_path("missing-file", extension), prefix + "a missing file gives adit::Error naming it");

    const std::string empty = work_path("empty", extension);
    write_file(empty, "");
    expect_clean_error(empty, prefix + "an empty file gives adit::Error naming it");

    const std::string garbage = work_path("garbage", extension);
    write_file(garbage, random_bytes(4096, 20240601));
    expect_clean_error(garbage, prefix + "random bytes give adit::Error naming the file");

    const std::string words = work_path("garbage-words", extension);
    write_file(words, random_text(200, 7));
    expect_error_or_valid(words, prefix + "random words give adit::Error or valid data");

    std::vector<Input> inputs;
    int n = 0;
    const bool dataset = dynamic_cast<const DatasetImporter*>(importer_.get()) != nullptr;
    for (const SampleFile& sample : dataset ? builtin_dataset_samples(extension) : builtin_samples(extension)) {
      const std::string path = work_path("sample-" + std::to_string(++n), extension);
      write_file(path, sample.contents);
      inputs.push_back({sample.label, path});
    }
    for (const std::string& path : context_.sample_files) {
      std::string e = fs::path(path).extension().string();
      std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (e == extension) inputs.push_back({fs::path(path).filename().string(), path});
    }
    if (inputs.empty()) {
      report_.note("no sample " + extension + " file: reading valid input was not checked (pass --sample FILE)");
      return;
    }
    for (const Input& input : inputs) check_valid_input(input, extension, prefix);
  }

  void check_valid_input(const Input& input, const std::string& extension, const std::string& prefix) {
    const std::string check = prefix + input.label + " reads with valid indices and finite coordinates";
    ReadOutcome o;
    if (!isolated_read(input.path, check, o)) return;
    if (o.verdict != Verdict::Data) {
      report_.fail(check, "failed: " + o.message);
    } else if (report_.expect(o.message.empty() && o.entities > 0, check,
                              o.entities == 0 ? "read no entities" : o.message)) {
      check_deterministic(input, prefix);
    }
    const std::string contents = read_file(input.path);
    for (double fraction : {0.25, 0.5, 0.75}) {
      const std::size_t size = static_cast<std::size_t>(fraction * static_cast<double>(contents.size()));
      const std::string path = work_path("truncated-" + std::to_string(static_cast<int>(fraction * 100)), extension);
      write_file(path, contents.substr(0, size));
      expect_error_or_valid(path, prefix + input.label + " cut to " + std::to_string(static_cast<int>(fraction * 100)) +
                                      "% gives adit::Error or valid data");
    }
  }

  void check_deterministic(const Input& input, const std::string& prefix) {
    const std::string check = prefix + input.label + " reads the same twice";
    IsolatedOutcome isolated = run_isolated(
        [&]() -> std::string {
          SilentProgress progress;
          ImportedData first = importer_->read(input.path, params_, progress);
          ImportedData second = importer_->read(input.path, params_, progress);
          std::string difference = find_difference(first, second);
          if (const auto* full = dynamic_cast<const DatasetImporter*>(importer_.get()); full && difference.empty())
            difference = find_difference(full->read_dataset(input.path, params_, progress),
                                         full->read_dataset(input.path, params_, progress));
          return difference;
        },
        kReadTimeoutSeconds);
    if (isolated.status != IsolatedOutcome::Status::Finished)
      report_.fail(check, "the importer " + isolated.text);
    else
      report_.expect(isolated.text.empty(), check, "the second read gave " + isolated.text);
  }

  std::shared_ptr<Importer> importer_;
  const BatteryContext& context_;
  Report& report_;
  ParamValues params_;
};

void run_importer_battery(const ComponentFactory& make, const BatteryContext& context, Report& report) {
  ImporterBattery(make_as<Importer>(make), context, report).run();
}

BatteryRegistration registration(Kind::Importer, "importer", run_importer_battery);

}  // namespace

// Referenced by the runner so the linker keeps this file (see battery.h).
void link_importer_battery() {}

}  // namespace adit::core::conformance
