#include "photometry_text.h"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include "lampyris/core/text.h"

namespace lampyris {

namespace {

bool isValidUtf8(const std::string& s) {
  size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    size_t extra = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : 9;
    if (extra == 9 || (extra > 0 && i + extra >= s.size())) return false;
    for (size_t k = 1; k <= extra; ++k)
      if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return false;
    i += extra + 1;
  }
  return true;
}

std::string latin1ToUtf8(const std::string& s) {
  std::string out;
  out.reserve(s.size() + 16);
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x80) {
      out += ch;
    } else {
      out += char(0xC0 | (c >> 6));
      out += char(0x80 | (c & 0x3F));
    }
  }
  return out;
}

constexpr const char* kSeparators = " \t,\f\v";

}  // namespace

std::string cleanText(const std::string& raw, std::vector<std::string>& warnings) {
  std::string s = raw;
  size_t end = s.size();
  bool trailingEof = false;
  while (end > 0 && (s[end - 1] == '\x1a' || s[end - 1] == '\n' || s[end - 1] == '\r' || s[end - 1] == ' ')) {
    trailingEof |= s[end - 1] == '\x1a';
    --end;
  }
  if (trailingEof) {
    s.resize(end);
    s += '\n';
    warnings.push_back("trailing DOS end-of-file byte 0x1A ignored");
  }
  if (s.find('\x1a') != std::string::npos) {
    for (char& c : s)
      if (c == '\x1a') c = ' ';
    warnings.push_back("stray 0x1A bytes read as blanks");
  }
  if (!isValidUtf8(s)) {
    s = latin1ToUtf8(s);
    warnings.push_back("text is not UTF-8; read as Latin-1 (ISO-8859-1)");
  }
  return s;
}

std::string formatShortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

double decimalQuantum(std::string_view token) {
  size_t i = 0;
  if (i < token.size() && (token[i] == '+' || token[i] == '-')) ++i;
  int decimals = 0;
  bool seenPoint = false, seenDigit = false;
  for (; i < token.size(); ++i) {
    const char c = token[i];
    if (c >= '0' && c <= '9') {
      seenDigit = true;
      if (seenPoint) ++decimals;
    } else if (c == '.' && !seenPoint) {
      seenPoint = true;
    } else {
      break;
    }
  }
  if (!seenDigit) return 0;
  long exponent = 0;
  if (i < token.size() && (token[i] == 'e' || token[i] == 'E')) {
    const auto e = parseInt(token.substr(i + 1));
    if (!e) return 0;
    exponent = *e;
  } else if (i != token.size()) {
    return 0;
  }
  return std::pow(10.0, double(exponent - decimals));
}

TokenStream::TokenStream(const std::vector<std::string_view>& lines, size_t firstLine, std::string name)
    : lines_(lines), line_(firstLine), name_(std::move(name)), lastLine_(int(firstLine)) {}

bool TokenStream::next(std::string_view& token, int& line) {
  while (line_ < lines_.size()) {
    const std::string_view l = lines_[line_];
    const size_t b = l.find_first_not_of(kSeparators, pos_);
    if (b == std::string_view::npos) {
      ++line_;
      pos_ = 0;
      continue;
    }
    size_t e = l.find_first_of(kSeparators, b);
    if (e == std::string_view::npos) e = l.size();
    token = l.substr(b, e - b);
    line = int(line_ + 1);
    pos_ = e;
    return true;
  }
  return false;
}

Status TokenStream::number(const char* what, double& out) {
  std::string_view tok;
  int line = 0;
  if (!next(tok, line)) return makeError(name_, int(lines_.size()), std::string("found end of file, expected ") + what);
  last_ = tok;
  lastLine_ = line;
  const auto v = parseDouble(tok);
  if (!v) return makeError(name_, line, "found '" + std::string(tok) + "', expected " + what + " (a number)");
  out = *v;
  return {};
}

Status TokenStream::integer(const char* what, long lo, long hi, long& out) {
  double v = 0;
  LAMPYRIS_TRY(number(what, v));
  if (!(v == std::floor(v) && v >= double(lo) && v <= double(hi)))
    return errorAtLast(std::string(what) + ": an integer from " + std::to_string(lo) + " to " + std::to_string(hi));
  out = long(v);
  return {};
}

Error TokenStream::errorAtLast(const std::string& expected) const {
  return makeError(name_, lastLine_, "found " + std::string(last_) + ", expected " + expected);
}

Status TokenStream::expectEnd(std::vector<std::string>& warnings, const std::string& afterWhat) {
  std::string_view tok;
  int line = 0;
  if (!next(tok, line)) return {};
  std::string_view more;
  int moreLine = 0;
  if (toLower(tok) == "end" && !next(more, moreLine)) {
    warnings.push_back("line " + std::to_string(line) + ": trailing 'END' word ignored");
    return {};
  }
  return makeError(name_, line, "found '" + std::string(tok) + "' after " + afterWhat + ", expected end of file");
}

}  // namespace lampyris
