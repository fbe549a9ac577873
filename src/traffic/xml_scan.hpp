#pragma once
// A small pull scanner over XML tags, enough for SUMO's flat files (nets, routes, FCD output):
// elements and attributes, comments, declarations. No DTDs, no namespaces, no text content.
// Written here because the tool reads SUMO files that libsumo does not expose (edge types, FCD)
// and a full XML library would be a dependency for a few dozen lines of parsing.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace shm::traffic {

struct XmlTag {
  std::string_view name;
  bool closing = false;       ///< </name>
  bool self_closing = false;  ///< <name ... />
  std::vector<std::pair<std::string_view, std::string_view>> attrs;  ///< raw (still escaped) values

  /// Raw value of attribute `key`, if present.
  std::optional<std::string_view> attr(std::string_view key) const;
};

class XmlScanner {
public:
  /// Scans `text`, which must outlive the scanner and the tags it returns.
  explicit XmlScanner(std::string_view text) : text_(text) {}

  /// Moves to the next element tag (skipping comments, <?...?> and <!...>); false at the end.
  /// Throws core::Error("xml", ...) naming the line of a malformed tag.
  bool next(XmlTag& tag);
  /// 1-based line of the last tag returned.
  size_t line() const { return line_; }

private:
  std::string_view text_;
  size_t pos_ = 0;
  size_t line_ = 1;
  size_t counted_ = 0;  ///< text_ position up to which line_ counts newlines
};

/// Replaces the five predefined XML entities and numeric character references.
std::string xmlUnescape(std::string_view raw);
/// Escapes & < > " for an attribute value.
std::string xmlEscape(std::string_view text);
/// Parses a decimal number of an attribute; throws core::Error(where, ...) naming it.
double parseNumber(std::string_view text, std::string_view what, const std::string& where);

}  // namespace shm::traffic
