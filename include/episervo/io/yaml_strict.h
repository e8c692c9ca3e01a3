#pragma once
/// \file yaml_strict.h
/// \brief Strict YAML input: a plain document tree, typed readers and InputError.
///
/// yaml-cpp accepts duplicate keys, `.nan`, `.inf` and any key at all; this layer
/// refuses them. A file is parsed once into a YamlValue tree (duplicate keys are
/// rejected there, with the line of both occurrences), and the typed readers
/// below turn its scalars into numbers, integers, booleans and strings, refusing
/// wrong types, NaN and infinity. Every failure is an InputError naming the file,
/// the 1-based line and the dotted key.
///
/// yaml-cpp itself stays inside src/io/yaml_strict.cpp: this header does not
/// include it, so the tree is a plain struct.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace episervo {
namespace io {

/// Bad user input (a configuration or scene file, or a `--set` override).
/// The application maps it to exit status 2.
///
/// what() is `FILE:LINE: KEY: MESSAGE`, for example
/// `fig2.yaml:12: controller.Th_rad: expected a number in (0, pi/2), got 2`.
/// LINE is 1-based; when it is unknown (line 0: a `--set` override, a default
/// value, a missing file, a command-line option) the `:LINE` part is left out:
/// `FILE: KEY: MESSAGE`. When there is no key (a YAML syntax error, a missing
/// file) the `KEY: ` part is left out. For an override, FILE is the override
/// itself, `--set KEY=VALUE` (overrideOrigin()).
class InputError : public std::runtime_error {
public:
  /// \param file     the file name as the user gave it, or `--set` for an override
  /// \param line     1-based line, 0 if unknown
  /// \param key      dotted key such as `controller.kc` or `quads[0].texture.image`; may be empty
  /// \param message  what was expected and what was found
  InputError(std::string file, int line, std::string key, std::string message);

  const std::string& file() const { return file_; }        ///< file, or `--set`
  int line() const { return line_; }                       ///< 1-based line, 0 if unknown
  const std::string& key() const { return key_; }          ///< dotted key, may be empty
  const std::string& message() const { return message_; }  ///< the message without the location

private:
  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
};

/// The start of InputError::what() for \p file and \p line: `FILE:LINE: `, or
/// `FILE: ` for line 0 (control characters escaped, as in what()).
std::string locationPrefix(const std::string& file, int line);

/// The FILE of an error about the override `--set TEXT`: `--set TEXT`.
std::string overrideOrigin(const std::string& text);

/// True when \p file names a `--set` override (overrideOrigin(), or `--set`
/// alone).
bool isOverrideOrigin(const std::string& file);

struct YamlEntry;

/// One node of a parsed YAML document, stripped of yaml-cpp types.
struct YamlValue {
  enum class Kind { Null, Scalar, Sequence, Map };
  Kind kind = Kind::Null;
  std::string scalar;              ///< Kind::Scalar: the text as written (without quotes)
  bool plain = true;               ///< Kind::Scalar: false if quoted, a block scalar or
                                   ///< tagged: always a string
  int line = 0;                    ///< 1-based line where the node starts, 0 if unknown
  std::vector<YamlValue> items;    ///< Kind::Sequence: the items, in order
  std::vector<YamlEntry> entries;  ///< Kind::Map: the entries in file order; keys are unique

  /// The entry with key \p key, or nullptr.
  const YamlEntry* find(const std::string& key) const;
};

/// One `key: value` entry of a map.
struct YamlEntry {
  std::string key;   ///< the key's text
  int key_line = 0;  ///< 1-based line of the key, 0 if unknown
  YamlValue value;
};

/// Where a value sits, for error messages: file, dotted key, line.
struct Location {
  std::string file;  ///< file name, or `--set`
  std::string key;   ///< dotted key of the value (empty: the document root)
  int line = 0;      ///< 1-based line, 0 if unknown

  /// The location of map entry \p name inside this one (`robot` + `max_v_mps` -> `robot.max_v_mps`).
  Location child(const std::string& name, int child_line) const;
  /// The location of list item \p index inside this one (`quads` -> `quads[2]`).
  Location item(std::size_t index, int item_line) const;
};

/// A file's root map, with the Location of each of its keys (the sweep and comparison loaders).
struct YamlDocument {
  YamlValue doc;
  Location root;
  /// The location of the root's entry \p name: its key's line (0 when the entry is absent).
  Location at(const std::string& name) const;
};

/// Throws InputError(where.file, where.line, where.key, message).
[[noreturn]] void fail(const Location& where, const std::string& message);

/// Parses the YAML file \p path. Throws InputError if the file cannot be read,
/// is not valid YAML (with the parser's line), holds more than one document, or
/// repeats a key in a map. An empty file gives a Null value.
YamlValue parseYamlFile(const std::string& path);

/// Parses \p text as YAML; \p file names the origin in error messages.
YamlValue parseYamlString(const std::string& text, const std::string& file);

/// A short description of a value for "got ..." messages: `"abc"`, `2.5`, `a list`, `a map`, `nothing`.
std::string describe(const YamlValue& value);

/// A finite number (integer or float syntax). Rejects quoted strings, `.nan`,
/// `.inf`, lists, maps and nulls.
double readNumber(const YamlValue& value, const Location& where);

/// A signed integer in decimal notation; rejects floats such as `2.5` or `2.0`.
std::int64_t readInteger(const YamlValue& value, const Location& where);

/// A signed integer that fits an `int`.
int readInt(const YamlValue& value, const Location& where);

/// A non-negative integer that fits 64 bits.
std::uint64_t readUnsigned(const YamlValue& value, const Location& where);

/// `true` or `false`.
bool readBool(const YamlValue& value, const Location& where);

/// A scalar, as text (a plain `3` is accepted as the string "3").
std::string readString(const YamlValue& value, const Location& where);

/// A list of exactly \p count finite numbers. \p shape names the items for the
/// message, e.g. `[x_m, z_m, phi_deg]`.
std::vector<double> readNumbers(const YamlValue& value, const Location& where, std::size_t count,
                                const std::string& shape = "");

/// A list of exactly \p count integers that fit an `int`.
std::vector<int> readInts(const YamlValue& value, const Location& where, std::size_t count,
                          const std::string& shape = "");

/// One of \p names; otherwise an InputError listing them (with a suggestion for a near miss).
/// Returns the index of the name in \p names.
std::size_t readChoice(const YamlValue& value, const Location& where, const std::vector<std::string>& names);

/// Fails unless \p value is a map (a Null value counts as an empty map).
void expectMap(const YamlValue& value, const Location& where);

/// Fails unless \p value is a list.
void expectList(const YamlValue& value, const Location& where);

/// Fails on the first key of the map \p value that is not in \p allowed,
/// with a "did you mean" suggestion for a near miss.
void checkKeys(const YamlValue& value, const Location& where, const std::vector<std::string>& allowed);

/// Fails if the map \p value has no key \p name.
void requireKey(const YamlValue& value, const Location& where, const std::string& name);

/// Levenshtein distance between \p a and \p b.
std::size_t editDistance(const std::string& a, const std::string& b);

/// The candidate that \p unknown most likely misspells, or "" if none is close:
/// edit distance at most 3 (case-insensitive), one being a prefix of the other
/// (at least 3 characters), or the same last dotted component under another parent.
std::string suggestKey(const std::string& unknown, const std::vector<std::string>& candidates);

/// The unknown-key message: "unknown key; did you mean `x`?" or a list of the
/// allowed keys when nothing is close.
std::string unknownKeyMessage(const std::string& unknown, const std::vector<std::string>& candidates,
                              const std::vector<std::string>& listed);

/// The shortest decimal text that reads back as exactly \p value, in a form that
/// YAML 1.1 and 1.2 readers both take as a float or an integer (`0.01`, `120`, `1.0e-06`).
std::string formatNumber(double value);

/// \p values as a YAML flow list, `[a, b, c]`, each written by formatNumber().
std::string formatNumbers(const std::vector<double>& values);

/// \p text as a double-quoted YAML scalar, with escapes.
std::string quoteString(const std::string& text);

}  // namespace io
}  // namespace episervo
