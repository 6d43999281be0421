#include "part21_scan.h"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "lampyris/core/text.h"

namespace lampyris::cad::detail {

namespace {

struct Statement {
  std::string text;  // without the closing ';', comments removed, trimmed
  int line = 0;      // where it starts
};

std::string hexByte(unsigned char c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "0x%02X", c);
  return buf;
}

// Part 21 text is printable ASCII plus line breaks; bytes >= 0x80 are tolerated (some writers
// put UTF-8 in strings), control bytes are not.
Status checkText(const std::string& file, std::string_view text) {
  for (size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 && c != '\n' && c != '\r' && c != '\t' && c != '\f') {
      return makeError(
          file, 0,
          "byte offset " + std::to_string(i) + ": found binary byte " + hexByte(c) + ", expected ISO 10303-21 text");
    }
  }
  return {};
}

// Splits into ';'-terminated statements, skipping /* */ comments and honouring '...' strings.
Result<std::vector<Statement>> splitStatements(const std::string& file, std::string_view text, std::string& tail) {
  std::vector<Statement> out;
  Statement cur;
  int line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
      const int start = line;
      const size_t end = text.find("*/", i + 2);
      if (end == std::string_view::npos)
        return makeError(file, start, "comment '/*' is never closed (truncated file?)");
      for (size_t k = i; k < end; ++k) line += text[k] == '\n';
      i = end + 1;
      if (!cur.text.empty()) cur.text += ' ';
      continue;
    }
    if (cur.text.empty() && std::isspace(static_cast<unsigned char>(c))) continue;
    if (cur.text.empty()) cur.line = line;
    if (c == '\'') {
      const int start = line;
      size_t k = i + 1;
      for (;; ++k) {
        if (k >= text.size()) return makeError(file, start, "string is never closed (truncated file?)");
        if (text[k] == '\n') ++line;
        if (text[k] == '\'') {
          if (k + 1 < text.size() && text[k + 1] == '\'') {
            ++k;
            continue;
          }
          break;
        }
      }
      cur.text.append(text.substr(i, k - i + 1));
      i = k;
      continue;
    }
    if (c == ';') {
      cur.text = std::string(trim(cur.text));
      out.push_back(cur);
      cur = Statement{};
      continue;
    }
    cur.text += c;
  }
  tail = std::string(trim(cur.text));
  if (!tail.empty()) tail = std::to_string(cur.line) + ":" + tail.substr(0, 40);
  return out;
}

std::string upperKeyword(const std::string& s) {
  std::string k;
  for (char c : s) {
    if (std::isspace(static_cast<unsigned char>(c)) || c == '(') break;
    k += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  }
  return k;
}

std::string shortQuote(const std::string& s) { return "'" + (s.size() > 40 ? s.substr(0, 40) + "..." : s) + "'"; }

// The quoted strings of a header entity, in order.
std::vector<std::string> quotedStrings(const std::string& s) {
  std::vector<std::string> out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\'') continue;
    std::string v;
    size_t k = i + 1;
    for (; k < s.size(); ++k) {
      if (s[k] == '\'') {
        if (k + 1 < s.size() && s[k + 1] == '\'') {
          v += '\'';
          ++k;
          continue;
        }
        break;
      }
      v += s[k];
    }
    out.push_back(v);
    i = k;
  }
  return out;
}

}  // namespace

bool isMechanicalStepSchema(const std::string& schema) {
  const std::string s = toLower(schema);
  for (const char* known : {"config_control_design", "automotive_design", "ap203", "ap214", "ap242",
                            "managed_model_based_3d_engineering", "ccd_cla_gvp_ast", "cc2"}) {
    if (s.find(known) != std::string::npos) return true;
  }
  return false;
}

// A Part 21 file opens with 'ISO-10303-21;' (comments aside): anything else is not a STEP file,
// said before its text is parsed as one (a scene's apostrophe is not an unclosed string).
Status checkMagic(const std::string& file, std::string_view text) {
  size_t i = text.starts_with("\xEF\xBB\xBF") ? 3 : 0;  // a UTF-8 byte-order mark
  int line = 1;
  while (i < text.size()) {
    if (text[i] == '\n') ++line;
    if (std::isspace(static_cast<unsigned char>(text[i]))) {
      ++i;
    } else if (text.substr(i, 2) == "/*" && text.find("*/", i + 2) != std::string_view::npos) {
      const size_t end = text.find("*/", i + 2) + 2;
      for (size_t k = i; k < end; ++k) line += text[k] == '\n';
      i = end;
    } else {
      break;
    }
  }
  const std::string_view head = text.substr(i, 12);
  std::string upper(head);
  for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
  if (upper == "ISO-10303-21") return {};
  const std::string_view firstLine = text.substr(i, std::min(text.find('\n', i), text.size()) - i);
  return makeError(file, line,
                   "found " + shortQuote(std::string(firstLine)) +
                       " at the start, expected 'ISO-10303-21;': not a STEP Part 21 file");
}

Result<Part21Summary> scanPart21(const std::string& file, std::string_view text) {
  if (trim(text).empty()) return makeError(file, 0, "file is empty, expected an ISO 10303-21 STEP file");
  LAMPYRIS_TRY(checkText(file, text));
  LAMPYRIS_TRY(checkMagic(file, text));
  std::string tail;
  LAMPYRIS_ASSIGN_OR_RETURN(const std::vector<Statement> st, splitStatements(file, text, tail));
  auto expectAt = [&](size_t i, const std::string& keyword, const std::string& expected) -> Status {
    if (i >= st.size()) return makeError(file, 0, "file ends before " + expected + " (truncated file?)");
    if (upperKeyword(st[i].text) != keyword)
      return makeError(file, st[i].line, "found " + shortQuote(st[i].text) + ", expected " + expected);
    return {};
  };
  LAMPYRIS_TRY(expectAt(0, "ISO-10303-21", "'ISO-10303-21;' (a STEP Part 21 file)"));
  LAMPYRIS_TRY(expectAt(1, "HEADER", "'HEADER;'"));
  Part21Summary summary;
  size_t i = 2;
  bool sawSchema = false;
  for (; i < st.size() && upperKeyword(st[i].text) != "ENDSEC"; ++i) {
    const std::string key = upperKeyword(st[i].text);
    if (key == "DATA" || key == "END-ISO-10303-21")
      return makeError(file, st[i].line, "found " + shortQuote(st[i].text) + ", expected 'ENDSEC;' closing the HEADER");
    if (key == "FILE_SCHEMA") {
      sawSchema = true;
      summary.schemas = quotedStrings(st[i].text);
    } else if (key == "FILE_NAME") {
      const auto q = quotedStrings(st[i].text);
      if (q.size() >= 5) summary.originatingSystem = q[q.size() - 2];
    }
  }
  if (i >= st.size()) return makeError(file, 0, "file ends inside the HEADER section (truncated file?)");
  if (!sawSchema)
    return makeError(file, st[i].line,
                     "HEADER has no FILE_SCHEMA, expected FILE_DESCRIPTION, FILE_NAME and FILE_SCHEMA");
  LAMPYRIS_TRY(expectAt(++i, "DATA", "'DATA;'"));
  bool inData = true;
  for (++i; i < st.size(); ++i) {
    const std::string key = upperKeyword(st[i].text);
    if (key == "END-ISO-10303-21") {
      if (inData) return makeError(file, st[i].line, "found 'END-ISO-10303-21;' inside DATA, expected 'ENDSEC;' first");
      if (i + 1 != st.size())
        return makeError(
            file, st[i + 1].line,
            "found " + shortQuote(st[i + 1].text) + " after 'END-ISO-10303-21;', expected the end of the file");
      if (!tail.empty())
        return makeError(file, std::stoi(tail), "found text after 'END-ISO-10303-21;', expected the end of the file");
      return summary;
    }
    if (key == "ENDSEC") {
      inData = false;
      continue;
    }
    if (key == "DATA") {
      inData = true;
      continue;
    }
    if (!inData)
      return makeError(
          file, st[i].line,
          "found " + shortQuote(st[i].text) + " between sections, expected 'DATA;' or 'END-ISO-10303-21;'");
    if (st[i].text.empty() || st[i].text[0] != '#')
      return makeError(file, st[i].line, "found " + shortQuote(st[i].text) + ", expected an entity instance '#N=...;'");
    ++summary.entityCount;
  }
  const int lastLine = st.empty() ? 0 : st.back().line;
  return makeError(file, lastLine,
                   std::string("file ends ") + (inData ? "inside the DATA section" : "after ENDSEC") +
                       " without 'END-ISO-10303-21;' (truncated file?)");
}

}  // namespace lampyris::cad::detail
