#include "scene/table_reader.hpp"

#include <toml.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <iterator>
#include <memory>
#include <sstream>

namespace gc {

// A TomlValue* is a toml::value* under a name the header can declare without toml11; it is only
// ever turned back into the toml::value it was made from.
namespace {

const TomlValue* wrap(const toml::value& v) { return reinterpret_cast<const TomlValue*>(&v); }
const toml::value& unwrap(const TomlValue* v) { return *reinterpret_cast<const toml::value*>(v); }

}  // namespace

namespace {

const toml::value& emptyTable() {
  static const toml::value empty = toml::table{};
  return empty;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? v <= lo : v < lo) return false;
  if (hi_open ? v >= hi : v > hi) return false;
  return true;
}

std::string Range::text() const {
  std::string s = lo_open ? "(" : "[";
  s += formatNumber(lo) + ", ";
  s += hi >= 1e300 ? "inf" : formatNumber(hi);
  s += (hi_open || hi >= 1e300) ? ")" : "]";
  return s;
}

// Scene files are a few kB; a bound keeps a mistaken path (/dev/zero, a data file) from being
// read for ever, and a bound on nesting keeps the TOML parser, which recurses per level, on its stack.
constexpr std::uintmax_t kMaxSceneBytes = 1 << 20;
constexpr int kMaxSceneNesting = 32;

namespace {

// The deepest nesting of arrays and inline tables in TOML `text` (strings and comments skipped).
int tomlNesting(const std::string& text) {
  int depth = 0, deepest = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '#') {
      while (i < text.size() && text[i] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const bool triple = text.compare(i, 3, std::string(3, c)) == 0;
      i += triple ? 3 : 1;
      for (; i < text.size(); ++i) {
        if (c == '"' && text[i] == '\\') {
          ++i;
        } else if (triple ? text.compare(i, 3, std::string(3, c)) == 0 : text[i] == c) {
          if (triple) i += 2;
          break;
        } else if (!triple && text[i] == '\n') {
          break;
        }
      }
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

}  // namespace

TableReader TableReader::open(const std::string& file) { return parse(sceneFileText(file), file); }

std::string sceneFileText(const std::string& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::is_regular_file(status))
    throw SceneError(file + ": cannot be read as a scene: " + (ec ? ec.message() : std::string("not a regular file")));
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  if (ec || bytes > kMaxSceneBytes)
    throw SceneError(file + ": is " + std::to_string(bytes) + " bytes, more than a scene file holds (at most " +
                     std::to_string(kMaxSceneBytes) + "): is it the right file?");
  std::string text;
  {
    std::ifstream in(file, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return text;
}

TableReader TableReader::parse(const std::string& text, const std::string& file) {
  if (text.size() > kMaxSceneBytes)
    throw SceneError(file + ": is " + std::to_string(text.size()) + " bytes, more than a scene file holds (at most " +
                     std::to_string(kMaxSceneBytes) + ")");
  const int nesting = tomlNesting(text);
  if (nesting > kMaxSceneNesting)
    throw SceneError(file + ": arrays or tables nested " + std::to_string(nesting) + " deep (at most " +
                     std::to_string(kMaxSceneNesting) + "; a scene needs 2)");
  std::shared_ptr<const toml::value> root;
  try {
    std::istringstream in(text);  // the text measured above, not the file read again
    root = std::make_shared<const toml::value>(toml::parse(in, file));
  } catch (const toml::syntax_error& e) {
    throw SceneError(file + ": not a valid TOML file:\n" + e.what());
  } catch (const std::exception& e) {
    throw SceneError(file + ": cannot be read: " + e.what());
  }
  TableReader r(wrap(*root), file, "");
  r.root_ = root;
  return r;
}

TableReader::TableReader(const TomlValue* table, std::string file, std::string where)
    : table_(table), file_(std::move(file)), where_(std::move(where)) {}

std::string TableReader::name(const std::string& key) const {
  return file_ + ": " + (where_.empty() ? "" : "[" + where_ + "] ") + key;
}

void TableReader::fail(const std::string& key, const std::string& message) const {
  throw SceneError(name(key) + " " + message);
}

bool TableReader::has(const std::string& key) const {
  return unwrap(table_).is_table() && unwrap(table_).as_table().count(key) > 0;
}

namespace {

std::mutex asked_mutex;
std::set<std::pair<std::string, std::string>>& askedKeys() {
  static std::set<std::pair<std::string, std::string>> asked;
  return asked;
}

thread_local KeyRecord* active_record = nullptr;

// The shortest decimal that reads back to v, as TOML takes it (a float keeps a '.' or an exponent).
std::string tomlNumber(double v, bool integer) {
  if (integer) return std::to_string(static_cast<long long>(v));
  char buf[40];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  std::string out = buf;
  if (out.find_first_of(".eEn") == std::string::npos) out += ".0";
  return out;
}

std::string tomlString(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

KeyRecord::KeyRecord() : outer_(active_record) { active_record = this; }
KeyRecord::~KeyRecord() { active_record = outer_; }
void KeyRecord::add(KeyDeclaration d) {
  for (const KeyDeclaration& k : keys_)
    if (k.table == d.table && k.key == d.key) return;
  keys_.push_back(std::move(d));
}

namespace {

// Records what a reader declared for `key` (nothing when no KeyRecord is alive).
void declare(const std::string& where, const std::string& key, KeyDeclaration d) {
  if (!active_record) return;
  d.table = where.substr(0, where.find(" #"));
  d.key = key;
  active_record->add(std::move(d));
}

KeyDeclaration numberDeclaration(double v, Range range) {
  KeyDeclaration d;
  d.kind = KeyDeclaration::Kind::Number;
  d.number = v;
  d.value_toml = tomlNumber(v, false);
  d.range = range;
  return d;
}

}  // namespace

std::set<std::pair<std::string, std::string>> keysAskedFor() {
  std::lock_guard<std::mutex> lock(asked_mutex);
  return askedKeys();
}

const TomlValue* TableReader::get(const std::string& key) {
  known_.insert(key);
  {
    // "grain #2" is the table [[grain]]
    std::lock_guard<std::mutex> lock(asked_mutex);
    askedKeys().emplace(where_.substr(0, where_.find(" #")), key);
  }
  if (!has(key)) return nullptr;
  return wrap(unwrap(table_).as_table().at(key));
}

TableReader TableReader::table(const std::string& key) {
  const TomlValue* w = get(key);
  const toml::value* v = w ? &unwrap(w) : nullptr;
  const std::string where = where_.empty() ? key : where_ + "." + key;
  if (!v) {
    TableReader r(wrap(emptyTable()), file_, where);
    r.root_ = root_;
    return r;
  }
  if (!v->is_table()) fail(key, "must be a table ([" + where + "])");
  TableReader r(wrap(*v), file_, where);
  r.root_ = root_;
  return r;
}

std::vector<TableReader> TableReader::tables(const std::string& key) {
  std::vector<TableReader> out;
  const TomlValue* w = get(key);
  const toml::value* v = w ? &unwrap(w) : nullptr;
  if (!v) return out;
  if (!v->is_array()) fail(key, "must be an array of tables ([[" + key + "]])");
  const auto& array = v->as_array();
  for (std::size_t i = 0; i < array.size(); ++i) {
    const std::string where = key + " #" + std::to_string(i + 1);
    if (!array[i].is_table()) fail(key, "entry " + std::to_string(i + 1) + " must be a table");
    TableReader r(wrap(array[i]), file_, where);
    r.root_ = root_;
    out.push_back(std::move(r));
  }
  return out;
}

double TableReader::number(const std::string& key, double fallback, Range range) {
  const double x = readNumber(key, fallback, range);
  declare(where_, key, numberDeclaration(x, range));
  return x;
}

double TableReader::readNumber(const std::string& key, double fallback, Range range) {
  const TomlValue* w = get(key);
  const toml::value* v = w ? &unwrap(w) : nullptr;
  if (!v) return fallback;
  double x = 0;
  if (v->is_floating()) {
    x = v->as_floating();
  } else if (v->is_integer()) {
    x = static_cast<double>(v->as_integer());
  } else {
    fail(key, "must be a number, allowed range " + range.text());
  }
  if (!range.contains(x))
    fail(key, "= " + formatNumber(x) + " is outside the allowed range " + range.text());
  return x;
}

long long TableReader::integer(const std::string& key, long long fallback, long long lo,
                               long long hi) {
  const long long x = readInteger(key, fallback, lo, hi);
  KeyDeclaration d;
  d.kind = KeyDeclaration::Kind::Integer;
  d.number = static_cast<double>(x);
  d.value_toml = std::to_string(x);
  d.lo = lo, d.hi = hi;
  declare(where_, key, std::move(d));
  return x;
}

long long TableReader::readInteger(const std::string& key, long long fallback, long long lo, long long hi) {
  const TomlValue* w = get(key);
  const toml::value* v = w ? &unwrap(w) : nullptr;
  if (!v) return fallback;
  if (!v->is_integer())
    fail(key, "must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  const long long x = v->as_integer();
  if (x < lo || x > hi)
    fail(key, "= " + std::to_string(x) + " is outside the allowed range [" + std::to_string(lo) +
                  ", " + std::to_string(hi) + "]");
  return x;
}

bool TableReader::flag(const std::string& key, bool fallback) {
  const TomlValue* w = get(key);
  const toml::value* v = w ? &unwrap(w) : nullptr;
  if (v && !v->is_boolean()) fail(key, "must be true or false");
  const bool x = v ? v->as_boolean() : fallback;
  KeyDeclaration d;
  d.kind = KeyDeclaration::Kind::Flag;
  d.number = x;
  d.value_toml = x ? "true" : "false";
  declare(where_, key, std::move(d));
  return x;
}

std::string TableReader::text(const std::string& key, const std::string& fallback) {
  const std::string x = readText(key, fallback);
  KeyDeclaration d;
  d.kind = KeyDeclaration::Kind::Text;
  d.value_toml = tomlString(x);
  declare(where_, key, std::move(d));
  return x;
}

std::string TableReader::readText(const std::string& key, const std::string& fallback) {
  const TomlValue* w = get(key);
  const toml::value* v = w ? &unwrap(w) : nullptr;
  if (!v) return fallback;
  if (!v->is_string()) fail(key, "must be a string");
  return v->as_string().str;
}

std::string TableReader::choice(const std::string& key, const std::string& fallback,
                                const std::vector<std::string>& allowed) {
  const std::string s = readText(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), s) == allowed.end()) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + ("\"" + a + "\"");
    fail(key, "= \"" + s + "\" is not one of " + list);
  }
  KeyDeclaration d;
  d.kind = KeyDeclaration::Kind::Choice;
  d.value_toml = tomlString(s);
  d.allowed = allowed;
  declare(where_, key, std::move(d));
  return s;
}

std::vector<double> TableReader::numbers(const std::string& key, const std::vector<double>& fallback,
                                         Range range) {
  const std::vector<double> x = readNumbers(key, fallback, range);
  KeyDeclaration d;
  d.kind = KeyDeclaration::Kind::Numbers;
  d.numbers = x;
  d.range = range;
  d.value_toml = "[";
  for (std::size_t i = 0; i < x.size(); ++i) d.value_toml += (i ? ", " : "") + tomlNumber(x[i], false);
  d.value_toml += "]";
  declare(where_, key, std::move(d));
  return x;
}

std::vector<double> TableReader::readNumbers(const std::string& key, const std::vector<double>& fallback,
                                             Range range) {
  const TomlValue* w = get(key);
  const toml::value* v = w ? &unwrap(w) : nullptr;
  if (!v) return fallback;
  if (!v->is_array()) fail(key, "must be an array of numbers in " + range.text());
  std::vector<double> out;
  for (const auto& item : v->as_array()) {
    double x = 0;
    if (item.is_floating()) {
      x = item.as_floating();
    } else if (item.is_integer()) {
      x = static_cast<double>(item.as_integer());
    } else {
      fail(key, "must be an array of numbers in " + range.text());
    }
    if (!range.contains(x))
      fail(key, "holds " + formatNumber(x) + ", outside the allowed range " + range.text());
    out.push_back(x);
  }
  return out;
}

void TableReader::rejectUnknownKeys() const {
  if (!unwrap(table_).is_table()) return;
  for (const auto& [key, value] : unwrap(table_).as_table()) {
    if (known_.count(key)) continue;
    std::string best;
    std::size_t best_d = 1000, best_prefix = 0;
    std::string list;
    for (const auto& k : known_) {
      list += (list.empty() ? "" : ", ") + k;
      const std::size_t d = editDistance(key, k);
      std::size_t prefix = 0;
      while (prefix < key.size() && prefix < k.size() && key[prefix] == k[prefix]) ++prefix;
      // The closest key; between equally close ones, the one sharing the longest start.
      if (d < best_d || (d == best_d && prefix > best_prefix)) best_d = d, best = k, best_prefix = prefix;
    }
    std::string msg = "is not a known key";
    if (best_d <= 3) msg += " (did you mean '" + best + "'?)";
    msg += "; the keys of this table are: " + list;
    fail(key, msg);
  }
}

}  // namespace gc
