#include "text_source.h"

#include <charconv>
#include <cmath>
#include <iterator>

namespace adit::surface_io {

TextSource::TextSource(std::string label, std::string_view text)
    : label_(std::move(label)), text_(text) {}

bool TextSource::next_line(std::string_view& line) {
  if (position_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', position_);
  if (end == std::string_view::npos) end = text_.size();
  line = text_.substr(position_, end - position_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  position_ = end + 1;
  ++line_number_;
  return true;
}

double TextSource::fraction() const {
  return text_.empty() ? 1.0 : static_cast<double>(std::min(position_, text_.size())) / text_.size();
}

void TextSource::fail(const std::string& message) const {
  throw Error(label_ + ":" + std::to_string(line_number_) + ": " + message);
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::string_view trim(std::string_view text) {
  const char* blanks = " \t\r\n\f\v";
  std::size_t first = text.find_first_not_of(blanks);
  if (first == std::string_view::npos) return {};
  std::size_t last = text.find_last_not_of(blanks);
  return text.substr(first, last - first + 1);
}

std::string_view strip_comment(std::string_view line, char marker) {
  std::size_t at = line.find(marker);
  if (at != std::string_view::npos) line = line.substr(0, at);
  return trim(line);
}

namespace {
// Shown in messages; long garbage words are cut so a message stays one line.
std::string shown(std::string_view word) {
  std::string s(word.substr(0, 40));
  if (word.size() > 40) s += "...";
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return s;
}
}  // namespace

double parse_finite(const TextSource& source, std::string_view word, const char* what) {
  std::string_view digits = word;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  double value = 0;
  // from_chars: locale-independent, unlike strtod under a GUI's locale.
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty())
    source.fail(std::string(what) + " '" + shown(word) + "' is not a number");
  if (!std::isfinite(value))
    source.fail(std::string(what) + " '" + shown(word) + "' is not a finite number");
  return value;
}

long long parse_integer(const TextSource& source, std::string_view word, const char* what) {
  std::string_view digits = word;
  if (!digits.empty() && digits.front() == '+') digits.remove_prefix(1);
  long long value = 0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size() || digits.empty())
    source.fail(std::string(what) + " '" + shown(word) + "' is not an integer");
  return value;
}

}  // namespace adit::surface_io
