// Reading one table of a TOML scene file with validation: every key has a default and an allowed
// range, every error names the file, the table, the key and the range, and a key the reader never
// asked for (a typo) is an error, not silently ignored.
#pragma once

#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gc {

/// A value of the parsed TOML file: toml11's, known only to table_reader.cpp, so that the many
/// files that read scenes do not compile toml11 (it was most of their build time).
struct TomlValue;

/// A scene file that cannot be run as written. what() is the message for the user.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An interval of allowed values, printed as "(0, 1]" in errors.
struct Range {
  double lo, hi;
  bool lo_open = false, hi_open = false;
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range positive() { return {0, 1e300, true, false}; }
  static Range nonNegative() { return {0, 1e300, false, false}; }
  bool contains(double v) const;
  std::string text() const;
};

/// Every (table, key) a reader has asked for since the program started, the table as a scene
/// writes it ("column", "grain" for every [[grain]] entry; "" for top-level keys): what the
/// documentation of the scene keys must cover (tests/unit/scene_keys_doc_test.cpp).
std::set<std::pair<std::string, std::string>> keysAskedFor();

/// What a reader declared when it read one key: its kind, what it allows, and the value it resolved
/// (the file's, or the default), written as TOML. The readers are the one place a key is declared;
/// tests derive from these records what every key must do (change the run's fingerprint, or be
/// named as an output setting).
struct KeyDeclaration {
  enum class Kind { Number, Integer, Flag, Text, Choice, Numbers };
  std::string table, key;  // table as keysAskedFor names it
  Kind kind = Kind::Number;
  std::string value_toml;  // the resolved value: 0.5, 3, true, "hertz", [0, 0.3]
  double number = 0;       // the resolved value (Number, Integer, Flag as 0/1)
  std::vector<double> numbers;
  Range range{0, 0};                 // Number, Numbers
  long long lo = 0, hi = 0;          // Integer
  std::vector<std::string> allowed;  // Choice
};

/// While alive, records the declaration of every key read on this thread, in reading order (a key
/// read twice once, at its first read).
class KeyRecord {
 public:
  KeyRecord();
  ~KeyRecord();
  KeyRecord(const KeyRecord&) = delete;
  KeyRecord& operator=(const KeyRecord&) = delete;
  const std::vector<KeyDeclaration>& keys() const { return keys_; }
  void add(KeyDeclaration d);

 private:
  KeyRecord* outer_;
  std::vector<KeyDeclaration> keys_;
};

/// The text of a scene file, bounded in size as every scene reader bounds it; throws SceneError.
std::string sceneFileText(const std::string& file);

class TableReader {
 public:
  /// Reads the whole file; throws SceneError on a syntax error (with toml11's line and column).
  static TableReader open(const std::string& file);
  /// The same for a scene's text kept elsewhere (a checkpoint's copy); `file` names it in messages.
  static TableReader parse(const std::string& text, const std::string& file);

  bool has(const std::string& key) const;
  /// A sub-table; an empty one when absent.
  TableReader table(const std::string& key);
  /// An array of tables ([[key]]); empty when absent.
  std::vector<TableReader> tables(const std::string& key);

  double number(const std::string& key, double fallback, Range range);
  long long integer(const std::string& key, long long fallback, long long lo, long long hi);
  bool flag(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& allowed);
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback,
                              Range range);

  /// Throws SceneError for any key of this table that was never read.
  void rejectUnknownKeys() const;

  const std::string& file() const { return file_; }
  const std::string& where() const { return where_; }
  /// "file: [table] key" for messages.
  std::string name(const std::string& key) const;

 private:
  TableReader(const TomlValue* table, std::string file, std::string where);
  const TomlValue* get(const std::string& key);
  // The reads themselves; the public functions add the key's declaration to a live KeyRecord.
  double readNumber(const std::string& key, double fallback, Range range);
  long long readInteger(const std::string& key, long long fallback, long long lo, long long hi);
  std::string readText(const std::string& key, const std::string& fallback);
  std::vector<double> readNumbers(const std::string& key, const std::vector<double>& fallback, Range range);
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;

  std::shared_ptr<const void> root_;  // keeps the parsed file alive
  const TomlValue* table_;
  std::string file_;
  std::string where_;
  std::set<std::string> known_;
};

}  // namespace gc
