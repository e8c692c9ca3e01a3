/// \file yaml_strict.cpp
/// \brief The only user of yaml-cpp: parsing into YamlValue, strict typed readers.

#include "episervo/io/yaml_strict.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <system_error>

namespace episervo {
namespace io {

namespace {

/// \p text with control characters escaped (`\n`, `\x01`), so that what() is one line
/// even when a key, a file name or a `--set` value holds a newline.
std::string oneLine(const std::string& text) {
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) {
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (ch == '\r') {
      out += "\\r";
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    }
  }
  return out;
}

std::string formatWhat(const std::string& file, int line, const std::string& key, const std::string& message) {
  std::string what = locationPrefix(file, line);
  if (!key.empty()) what += oneLine(key) + ": ";
  return what + oneLine(message);
}

int lineOf(const YAML::Mark& mark) { return mark.line >= 0 ? mark.line + 1 : 0; }

std::string joinPath(const std::string& parent, const std::string& name) {
  return parent.empty() ? name : parent + "." + name;
}

/// Converts a yaml-cpp node tree into YamlValue. yaml-cpp shares an aliased node between
/// its anchor and every `*alias`, so the tree it builds can be a graph; the copy made here
/// refuses a node that contains itself (`a: &x [*x]`, which would recurse without end) and
/// stops at kMaxNodes nodes (nested aliases can expand exponentially: "billion laughs").
/// The largest real documents hold a few thousand values (scenes/cloud.yaml: about 650); at
/// 1 000 000 nodes the 256-byte billion-laughs input took 6 s of CPU to refuse under ASan
/// (the fuzzers' 10 s timeout, tests/fuzz/regressions/scenario/alias-billion-laughs).
class Converter {
public:
  static constexpr std::size_t kMaxNodes = 100000;

  explicit Converter(const std::string& file) : file_(file) {}

  YamlValue convert(const YAML::Node& node, const std::string& path) {
    YamlValue value;
    value.line = lineOf(node.Mark());
    if (++nodes_ > kMaxNodes) {
      throw InputError(file_, value.line, path,
                       "expected at most " + std::to_string(kMaxNodes) +
                           " values in the document (nested aliases expand to more)");
    }
    for (const auto& ancestor : ancestors_) {
      if (ancestor.first->is(node)) {
        throw InputError(file_, value.line, path, "an alias refers to a node that contains it (`" + ancestor.second +
                                                      "`): the value would be infinite");
      }
    }
    ancestors_.emplace_back(&node, path.empty() ? std::string("the document") : path);
    switch (node.Type()) {
      case YAML::NodeType::Undefined:
      case YAML::NodeType::Null:
        value.kind = YamlValue::Kind::Null;
        break;
      case YAML::NodeType::Scalar:
        value.kind = YamlValue::Kind::Scalar;
        value.scalar = node.Scalar();
        // yaml-cpp tags a plain (unquoted, untagged) scalar "?"; quoted and block scalars get "!".
        value.plain = node.Tag() == "?";
        break;
      case YAML::NodeType::Sequence: {
        value.kind = YamlValue::Kind::Sequence;
        std::size_t index = 0;
        for (const auto& item : node) {
          value.items.push_back(convert(item, path + "[" + std::to_string(index) + "]"));
          ++index;
        }
        break;
      }
      case YAML::NodeType::Map: {
        value.kind = YamlValue::Kind::Map;
        std::map<std::string, int> first_line;
        // yaml-cpp keeps both entries of a duplicated key in the map's iteration order.
        for (auto it = node.begin(); it != node.end(); ++it) {
          const int key_line = lineOf(it->first.Mark());
          if (!it->first.IsScalar()) {
            throw InputError(file_, key_line, path, "expected a plain scalar as a map key, got a list or a map");
          }
          const std::string key = it->first.Scalar();
          const std::string child_path = joinPath(path, key);
          const auto seen = first_line.find(key);
          if (seen != first_line.end()) {
            throw InputError(file_, key_line, child_path,
                             "duplicate key (first given on line " + std::to_string(seen->second) + ")");
          }
          first_line.emplace(key, key_line);
          value.entries.push_back(YamlEntry{key, key_line, convert(it->second, child_path)});
        }
        break;
      }
    }
    ancestors_.pop_back();
    return value;
  }

private:
  const std::string& file_;
  std::size_t nodes_ = 0;
  std::vector<std::pair<const YAML::Node*, std::string>> ancestors_;  ///< the nodes being converted, with their paths
};

/// Counts the documents of a stream and where each starts, without building them.
/// YAML::LoadAll() of yaml-cpp 0.7 never returns (and allocates without bound) when a `,`
/// stands outside a flow collection, e.g. a file holding just `,`: the parser reports an
/// empty document without consuming the token, again and again (jbeder/yaml-cpp#1040,
/// fixed upstream by PR #1319, after 0.8). Here a document that starts where the previous
/// one started ends the count.
class DocumentCounter : public YAML::EventHandler {
public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    starts.push_back(mark);
    roots.push_back(mark);
    depth_ = 0;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t, const std::string&) override {
    node(mark);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
    ++depth_;
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    node(mark);
    ++depth_;
  }
  void OnMapEnd() override { --depth_; }

  std::vector<YAML::Mark> starts;  ///< where each document starts (its first token)
  std::vector<YAML::Mark> roots;   ///< where each document's root node starts

private:
  void node(const YAML::Mark& mark) {
    if (depth_ == 0) roots.back() = mark;
  }
  int depth_ = 0;
};

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string lastComponent(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? key : key.substr(dot + 1);
}

std::string parentOf(const std::string& key) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? std::string() : key.substr(0, dot);
}

bool startsWith(const std::string& text, const std::string& prefix) {
  return text.size() >= prefix.size() && text.compare(0, prefix.size(), prefix) == 0;
}

/// Decimal integer syntax: [-+]?[0-9]+
bool isIntegerSyntax(const std::string& s) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (i == s.size()) return false;
  for (; i < s.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(s[i]))) return false;
  }
  return true;
}

/// YAML 1.2 core float syntax (without the special values): [-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?
bool isNumberSyntax(const std::string& s) {
  std::size_t i = 0;
  const auto digits = [&]() {
    const std::size_t start = i;
    while (i < s.size() && std::isdigit(static_cast<unsigned char>(s[i]))) ++i;
    return i - start;
  };
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  std::size_t mantissa = digits();
  if (i < s.size() && s[i] == '.') {
    ++i;
    mantissa += digits();
  }
  if (mantissa == 0) return false;
  if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
    ++i;
    if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
    if (digits() == 0) return false;
  }
  return i == s.size();
}

bool isNanText(const std::string& s) { return s == ".nan" || s == ".NaN" || s == ".NAN"; }

bool isInfText(const std::string& s) {
  const std::string body = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? s.substr(1) : s;
  return body == ".inf" || body == ".Inf" || body == ".INF";
}

std::string listShape(std::size_t count, const char* noun, const std::string& shape) {
  std::string text = "a list of " + std::to_string(count) + " " + noun;
  if (!shape.empty()) text += " " + shape;
  return text;
}

void expectListOf(const YamlValue& value, const Location& where, std::size_t count, const char* noun,
                  const std::string& shape) {
  if (value.kind != YamlValue::Kind::Sequence) {
    fail(where, "expected " + listShape(count, noun, shape) + ", got " + describe(value));
  }
  if (value.items.size() != count) {
    fail(where, "expected " + listShape(count, noun, shape) + ", got a list of " +
                    std::to_string(value.items.size()) + (value.items.size() == 1 ? " item" : " items"));
  }
}

}  // namespace

std::string locationPrefix(const std::string& file, int line) {
  return oneLine(file) + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": ";
}

std::string overrideOrigin(const std::string& text) { return "--set " + text; }

bool isOverrideOrigin(const std::string& file) { return file == "--set" || file.rfind("--set ", 0) == 0; }
InputError::InputError(std::string file, int line, std::string key, std::string message)
    : std::runtime_error(formatWhat(file, line, key, message)),
      file_(std::move(file)),
      line_(line),
      key_(std::move(key)),
      message_(std::move(message)) {}

const YamlEntry* YamlValue::find(const std::string& key) const {
  for (const auto& entry : entries) {
    if (entry.key == key) return &entry;
  }
  return nullptr;
}

Location Location::child(const std::string& name, int child_line) const {
  return Location{file, joinPath(key, name), child_line};
}

Location YamlDocument::at(const std::string& name) const {
  const YamlEntry* e = doc.find(name);
  return root.child(name, e ? e->key_line : 0);
}

Location Location::item(std::size_t index, int item_line) const {
  return Location{file, key + "[" + std::to_string(index) + "]", item_line};
}

void fail(const Location& where, const std::string& message) {
  throw InputError(where.file, where.line, where.key, message);
}

YamlValue parseYamlString(const std::string& text, const std::string& file) {
  YAML::Node document;
  try {
    // First count the documents with a guarded loop (not YAML::LoadAll(), see DocumentCounter),
    // then build the one document.
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    DocumentCounter counter;
    while (parser.HandleNextDocument(counter)) {
      const auto& starts = counter.starts;
      if (starts.size() >= 2 && starts[starts.size() - 1].pos == starts[starts.size() - 2].pos) {
        const YAML::Mark& stuck = starts.back();
        const std::size_t pos = stuck.pos >= 0 ? static_cast<std::size_t>(stuck.pos) : text.size();
        const std::string what = pos < text.size() ? "`" + text.substr(pos, 1) + "`" : "text";
        throw InputError(file, lineOf(stuck), "", "invalid YAML: unexpected " + what +
                                                      " (a `,` outside a [list] or {map}?)");
      }
    }
    if (counter.starts.empty()) return YamlValue{};
    if (counter.starts.size() > 1) {
      throw InputError(file, lineOf(counter.roots[1]), "", "expected one YAML document, got " +
                                                                std::to_string(counter.starts.size()));
    }
    document = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, lineOf(e.mark), "", "invalid YAML: " + e.msg);
  }
  try {
    return Converter(file).convert(document, "");
  } catch (const YAML::Exception& e) {
    throw InputError(file, lineOf(e.mark), "", "invalid YAML: " + e.msg);
  }
}

YamlValue parseYamlFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path, 0, "", "no such file");
  if (std::filesystem::is_directory(path, ec)) throw InputError(path, 0, "", "expected a file, got a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, 0, "", "cannot open the file for reading");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, 0, "", "cannot read the file");
  return parseYamlString(text.str(), path);
}

std::string describe(const YamlValue& value) {
  switch (value.kind) {
    case YamlValue::Kind::Null:
      return "nothing";
    case YamlValue::Kind::Sequence:
      return value.items.empty() ? "an empty list"
                                 : "a list of " + std::to_string(value.items.size()) +
                                       (value.items.size() == 1 ? " item" : " items");
    case YamlValue::Kind::Map:
      return "a map";
    case YamlValue::Kind::Scalar:
      break;
  }
  std::string text = value.scalar;
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  // Plain numbers and special values as written; any other text in quotes.
  const bool number_like = isNumberSyntax(value.scalar) || isNanText(value.scalar) || isInfText(value.scalar);
  return value.plain && number_like ? text : quoteString(text);
}

double readNumber(const YamlValue& value, const Location& where) {
  if (value.kind != YamlValue::Kind::Scalar) fail(where, "expected a number, got " + describe(value));
  const std::string& s = value.scalar;
  if (!value.plain) fail(where, "expected a number, got the string " + describe(value));
  if (isNanText(s)) fail(where, "expected a finite number, got " + s + " (NaN is not allowed)");
  if (isInfText(s)) fail(where, "expected a finite number, got " + s + " (infinity is not allowed)");
  if (!isNumberSyntax(s)) fail(where, "expected a number, got " + describe(value));
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  const char* last = s.data() + s.size();
  double result = 0.0;
  const auto [ptr, ec] = std::from_chars(first, last, result);
  if (ec == std::errc::result_out_of_range) {
    // Underflow to a subnormal or zero is harmless; overflow is not.
    const double approx = std::strtod(std::string(first, last).c_str(), nullptr);
    if (!std::isfinite(approx)) fail(where, "expected a finite number, got " + s + " (out of range)");
    result = approx;
  } else if (ec != std::errc() || ptr != last) {
    fail(where, "expected a number, got " + describe(value));
  }
  if (!std::isfinite(result)) fail(where, "expected a finite number, got " + s);
  return result;
}

std::int64_t readInteger(const YamlValue& value, const Location& where) {
  if (value.kind != YamlValue::Kind::Scalar) fail(where, "expected an integer, got " + describe(value));
  if (!value.plain) fail(where, "expected an integer, got the string " + describe(value));
  const std::string& s = value.scalar;
  if (!isIntegerSyntax(s)) fail(where, "expected an integer, got " + describe(value));
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  std::int64_t result = 0;
  const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), result);
  if (ec != std::errc() || ptr != s.data() + s.size()) fail(where, "expected an integer, got " + s + " (out of range)");
  return result;
}

int readInt(const YamlValue& value, const Location& where) {
  const std::int64_t result = readInteger(value, where);
  if (result < std::numeric_limits<int>::min() || result > std::numeric_limits<int>::max()) {
    fail(where, "expected an integer, got " + value.scalar + " (out of range)");
  }
  return static_cast<int>(result);
}

std::uint64_t readUnsigned(const YamlValue& value, const Location& where) {
  if (value.kind != YamlValue::Kind::Scalar) fail(where, "expected a non-negative integer, got " + describe(value));
  if (!value.plain) fail(where, "expected a non-negative integer, got the string " + describe(value));
  const std::string& s = value.scalar;
  if (!isIntegerSyntax(s) || s[0] == '-') fail(where, "expected a non-negative integer, got " + describe(value));
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  std::uint64_t result = 0;
  const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), result);
  if (ec != std::errc() || ptr != s.data() + s.size()) {
    fail(where, "expected a non-negative integer, got " + s + " (out of range)");
  }
  return result;
}

bool readBool(const YamlValue& value, const Location& where) {
  if (value.kind == YamlValue::Kind::Scalar && value.plain) {
    const std::string& s = value.scalar;
    if (s == "true" || s == "True" || s == "TRUE") return true;
    if (s == "false" || s == "False" || s == "FALSE") return false;
  }
  fail(where, "expected true or false, got " + describe(value));
}

std::string readString(const YamlValue& value, const Location& where) {
  if (value.kind != YamlValue::Kind::Scalar) fail(where, "expected a string, got " + describe(value));
  return value.scalar;
}

std::vector<double> readNumbers(const YamlValue& value, const Location& where, std::size_t count,
                                const std::string& shape) {
  expectListOf(value, where, count, "numbers", shape);
  std::vector<double> result;
  for (std::size_t i = 0; i < count; ++i) {
    result.push_back(readNumber(value.items[i], where.item(i, value.items[i].line)));
  }
  return result;
}

std::vector<int> readInts(const YamlValue& value, const Location& where, std::size_t count,
                          const std::string& shape) {
  expectListOf(value, where, count, "integers", shape);
  std::vector<int> result;
  for (std::size_t i = 0; i < count; ++i) {
    result.push_back(readInt(value.items[i], where.item(i, value.items[i].line)));
  }
  return result;
}

std::size_t readChoice(const YamlValue& value, const Location& where, const std::vector<std::string>& names) {
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : "|") + name;
  if (value.kind == YamlValue::Kind::Scalar) {
    const auto it = std::find(names.begin(), names.end(), value.scalar);
    if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
    const std::string suggestion = suggestKey(value.scalar, names);
    fail(where, "expected one of " + list + ", got " + quoteString(value.scalar) +
                    (suggestion.empty() ? "" : "; did you mean `" + suggestion + "`?"));
  }
  fail(where, "expected one of " + list + ", got " + describe(value));
}

void expectMap(const YamlValue& value, const Location& where) {
  if (value.kind != YamlValue::Kind::Map && value.kind != YamlValue::Kind::Null) {
    fail(where, "expected a map of keys, got " + describe(value));
  }
}

void expectList(const YamlValue& value, const Location& where) {
  if (value.kind != YamlValue::Kind::Sequence) fail(where, "expected a list, got " + describe(value));
}

void checkKeys(const YamlValue& value, const Location& where, const std::vector<std::string>& allowed) {
  for (const auto& entry : value.entries) {
    if (std::find(allowed.begin(), allowed.end(), entry.key) != allowed.end()) continue;
    std::vector<std::string> full;
    for (const auto& name : allowed) full.push_back(where.child(name, 0).key);
    const Location at = where.child(entry.key, entry.key_line);
    fail(at, unknownKeyMessage(at.key, full, allowed));
  }
}

void requireKey(const YamlValue& value, const Location& where, const std::string& name) {
  if (value.find(name) == nullptr) fail(where, "missing required key `" + name + "`");
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string suggestKey(const std::string& unknown, const std::vector<std::string>& candidates) {
  const std::string u = lower(unknown);
  const std::string u_leaf = lastComponent(u);
  const std::string u_parent = parentOf(u);
  std::size_t best_score = std::numeric_limits<std::size_t>::max();
  std::string best;
  for (const auto& candidate : candidates) {
    const std::string c = lower(candidate);
    if (startsWith(u, c + ".")) continue;  // `controller.xy`: not a misspelling of the section `controller`
    const std::string c_leaf = lastComponent(c);
    const std::string c_parent = parentOf(c);
    std::size_t score = std::numeric_limits<std::size_t>::max();
    const std::size_t distance = editDistance(u, c);
    if (distance <= 3 && distance < c_leaf.size()) {
      score = distance;  // a typo: 0 (case only) to 3
    } else if (u_parent == c_parent && std::min(u_leaf.size(), c_leaf.size()) >= 3 &&
               (startsWith(c_leaf, u_leaf) || startsWith(u_leaf, c_leaf))) {
      score = 4;  // a truncated or extended name: `max_v` for `max_v_mps`
    } else if (u_leaf == c_leaf && u_parent != c_parent) {
      score = 5;  // the right name in the wrong section
    }
    if (score < best_score) {
      best_score = score;
      best = candidate;
    }
  }
  return best;
}

std::string unknownKeyMessage(const std::string& unknown, const std::vector<std::string>& candidates,
                              const std::vector<std::string>& listed) {
  const std::string suggestion = suggestKey(unknown, candidates);
  if (!suggestion.empty()) return "unknown key; did you mean `" + suggestion + "`?";
  std::string list;
  for (const auto& name : listed) list += (list.empty() ? "" : ", ") + name;
  return "unknown key; expected one of: " + list;
}

std::string formatNumber(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  // The fewest significant digits that read back exactly, then fixed notation for
  // moderate exponents (`120`, `0.001`) and scientific otherwise (`1.0e-06`).
  char buffer[64];
  int digits = 1;
  for (; digits <= 17; ++digits) {
    std::snprintf(buffer, sizeof buffer, "%.*e", digits - 1, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  std::string text = buffer;
  const auto e = text.find('e');
  const int exponent = std::atoi(text.c_str() + e + 1);
  if (exponent >= -4 && exponent <= 15) {
    std::snprintf(buffer, sizeof buffer, "%.*f", std::max(0, digits - 1 - exponent), value);
    if (std::strtod(buffer, nullptr) == value) return buffer;
  }
  if (text.find('.') == std::string::npos) text.insert(e, ".0");
  return text;
}

std::string formatNumbers(const std::vector<double>& values) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) text += (i ? ", " : "") + formatNumber(values[i]);
  return text + "]";
}

std::string quoteString(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    switch (ch) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) {
          char hex[8];
          std::snprintf(hex, sizeof hex, "\\x%02x", c);
          out += hex;
        } else {
          out += ch;
        }
    }
  }
  return out + "\"";
}

}  // namespace io
}  // namespace episervo
