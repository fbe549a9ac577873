#include "traffic/xml_scan.hpp"

#include "core/error.hpp"
#include "core/quote.hpp"

#include <charconv>

namespace shm::traffic {

std::optional<std::string_view> XmlTag::attr(std::string_view key) const {
  for (const auto& [k, v] : attrs)
    if (k == key) return v;
  return std::nullopt;
}

namespace {
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
bool isNameChar(char c) { return !isSpace(c) && c != '=' && c != '>' && c != '/' && c != '<' && c != '"' && c != '\''; }
}  // namespace

bool XmlScanner::next(XmlTag& tag) {
  const auto fail = [&](const std::string& why) {
    throw core::Error("xml", "line " + std::to_string(line_) + ": " + why);
  };
  while (true) {
    const size_t lt = text_.find('<', pos_);
    if (lt == std::string_view::npos) return false;
    for (; counted_ < lt; ++counted_) line_ += text_[counted_] == '\n';
    if (text_.compare(lt, 4, "<!--") == 0) {
      const size_t end = text_.find("-->", lt + 4);
      if (end == std::string_view::npos) fail("unterminated comment");
      pos_ = end + 3;
      continue;
    }
    if (text_.compare(lt, 2, "<?") == 0 || text_.compare(lt, 2, "<!") == 0) {
      const size_t end = text_.find('>', lt);
      if (end == std::string_view::npos) fail("unterminated declaration");
      pos_ = end + 1;
      continue;
    }
    size_t p = lt + 1;
    tag = XmlTag{};
    if (p < text_.size() && text_[p] == '/') {
      tag.closing = true;
      ++p;
    }
    const size_t nameStart = p;
    while (p < text_.size() && isNameChar(text_[p])) ++p;
    if (p == nameStart) fail("element without a name");
    tag.name = text_.substr(nameStart, p - nameStart);
    while (true) {
      while (p < text_.size() && isSpace(text_[p])) ++p;
      if (p >= text_.size()) fail("unterminated tag <" + std::string(tag.name) + ">");
      if (text_[p] == '>') {
        ++p;
        break;
      }
      if (text_[p] == '/' && p + 1 < text_.size() && text_[p + 1] == '>') {
        tag.self_closing = true;
        p += 2;
        break;
      }
      const size_t keyStart = p;
      while (p < text_.size() && isNameChar(text_[p])) ++p;
      if (p == keyStart) fail("bad attribute in <" + std::string(tag.name) + ">");
      const std::string_view key = text_.substr(keyStart, p - keyStart);
      while (p < text_.size() && isSpace(text_[p])) ++p;
      if (p >= text_.size() || text_[p] != '=') fail("attribute '" + std::string(key) + "' without a value");
      ++p;
      while (p < text_.size() && isSpace(text_[p])) ++p;
      if (p >= text_.size() || (text_[p] != '"' && text_[p] != '\'')) fail("attribute '" + std::string(key) + "' is not quoted");
      const char quote = text_[p++];
      const size_t end = text_.find(quote, p);
      if (end == std::string_view::npos) fail("unterminated value of '" + std::string(key) + "'");
      tag.attrs.emplace_back(key, text_.substr(p, end - p));
      p = end + 1;
    }
    pos_ = p;
    return true;
  }
}

std::string xmlUnescape(std::string_view raw) {
  if (raw.find('&') == std::string_view::npos) return std::string(raw);
  std::string out;
  for (size_t i = 0; i < raw.size(); ++i) {
    if (raw[i] != '&') {
      out += raw[i];
      continue;
    }
    const size_t semi = raw.find(';', i);
    if (semi == std::string_view::npos) {
      out += raw.substr(i);
      break;
    }
    const std::string_view ent = raw.substr(i + 1, semi - i - 1);
    if (ent == "amp") out += '&';
    else if (ent == "lt") out += '<';
    else if (ent == "gt") out += '>';
    else if (ent == "quot") out += '"';
    else if (ent == "apos") out += '\'';
    else if (!ent.empty() && ent[0] == '#') {
      unsigned code = 0;
      const bool hex = ent.size() > 1 && (ent[1] == 'x' || ent[1] == 'X');
      std::from_chars(ent.data() + (hex ? 2 : 1), ent.data() + ent.size(), code, hex ? 16 : 10);
      if (code < 0x80) out += char(code);
      else if (code < 0x800) { out += char(0xC0 | (code >> 6)); out += char(0x80 | (code & 0x3F)); }
      else { out += char(0xE0 | (code >> 12)); out += char(0x80 | ((code >> 6) & 0x3F)); out += char(0x80 | (code & 0x3F)); }
    } else {
      out += raw.substr(i, semi - i + 1);
    }
    i = semi;
  }
  return out;
}

std::string xmlEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

double parseNumber(std::string_view text, std::string_view what, const std::string& where) {
  double v = 0.0;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || ptr != text.data() + text.size())
    throw core::Error(where, std::string(what) + " " + core::quoted(text) + " is not a number");
  return v;
}

}  // namespace shm::traffic
