// A text file read line by line with its line numbers, and the number
// parsing every text format needs. Errors name "file:line:".
#pragma once

#include <adit/error.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace adit::surface_io {

class TextSource {
 public:
  // `label` names the file in messages (usually its path).
  TextSource(std::string label, std::string_view text);

  // Next line without its line ending; false at end of text.
  bool next_line(std::string_view& line);
  std::size_t line_number() const { return line_number_; }
  const std::string& label() const { return label_; }
  // Fraction of the text consumed, for progress reports.
  double fraction() const;

  // "label:line: message" as an adit::Error.
  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string label_;
  std::string_view text_;
  std::size_t position_ = 0;
  std::size_t line_number_ = 0;
};

// Splits at spaces and tabs.
std::vector<std::string_view> split_words(std::string_view line);
// Removes a trailing comment starting at `marker` and surrounding blanks.
std::string_view strip_comment(std::string_view line, char marker);
std::string_view trim(std::string_view text);

// A finite real number; throws via source.fail() otherwise ("what" names the
// field: "x coordinate").
double parse_finite(const TextSource& source, std::string_view word, const char* what);
// A signed integer (OBJ indices may be negative).
long long parse_integer(const TextSource& source, std::string_view word, const char* what);

}  // namespace adit::surface_io
