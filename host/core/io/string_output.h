// An output stream that appends to a std::string the caller then takes
// without a copy (std::ostringstream::str() copies: twice the memory for a
// file of a gigabyte).
#pragma once

#include <ostream>
#include <streambuf>
#include <string>

namespace adit::core {

class StringOutput : public std::ostream {
 public:
  StringOutput() : std::ostream(&buffer_) {}
  std::string take() { return std::move(buffer_.text); }

 private:
  struct Buffer : std::streambuf {
    std::string text;
    int_type overflow(int_type c) override {
      if (c != traits_type::eof()) text.push_back(static_cast<char>(c));
      return traits_type::not_eof(c);
    }
    std::streamsize xsputn(const char* s, std::streamsize n) override {
      text.append(s, static_cast<std::size_t>(n));
      return n;
    }
  };
  Buffer buffer_;
};

}  // namespace adit::core
