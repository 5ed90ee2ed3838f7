// The binary form of a run's state in a checkpoint: numbers and arrays written as their bytes, so
// that a restored world holds exactly the values it had (a text form would round them), read back
// with every length checked against what is left, so that a truncated or foreign file is refused
// with a message instead of read past its end.
//
// A checkpoint is read only by the build that wrote it (collapse_checkpoint.hpp checks the tool
// version), on a machine of the same byte order: it is not an exchange format.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace gc {

/// A checkpoint that cannot be read back: what() says what was expected.
class StateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class StateWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const auto* p = reinterpret_cast<const char*>(&v);
    bytes_.append(p, sizeof v);
  }
  template <class T>
  void putVector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    if (!v.empty()) bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void putString(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_.append(s);
  }
  /// A label before each part, checked on reading: a part read in the wrong place fails at once.
  void tag(const char* name) { putString(name); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class StateReader {
 public:
  explicit StateReader(std::string bytes, std::string source) : bytes_(std::move(bytes)), source_(std::move(source)) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    need(sizeof v);
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  template <class T>
  std::vector<T> getVector() {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::uint64_t n = get<std::uint64_t>();
    if (n > (bytes_.size() - at_) / sizeof(T)) fail("an array of " + std::to_string(n) + " values");
    std::vector<T> v(static_cast<std::size_t>(n));
    if (n) std::memcpy(v.data(), bytes_.data() + at_, n * sizeof(T));
    at_ += n * sizeof(T);
    return v;
  }
  /// An array that must hold `n` values (the world it is restored into has that many).
  template <class T>
  std::vector<T> getVector(std::size_t n, const char* what) {
    std::vector<T> v = getVector<T>();
    if (v.size() != n)
      fail(std::string(what) + " of " + std::to_string(n) + " values (it holds " + std::to_string(v.size()) + ")");
    return v;
  }
  std::string getString() {
    const std::uint64_t n = get<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(at_, static_cast<std::size_t>(n));
    at_ += n;
    return s;
  }
  void expectTag(const char* name) {
    const std::size_t before = at_;
    const std::uint64_t n = bytes_.size() - at_ >= sizeof(std::uint64_t) ? peekLength() : 0;
    if (n != std::strlen(name) || getString() != name) {
      at_ = before;
      fail(std::string("the part '") + name + "'");
    }
  }
  bool atEnd() const { return at_ == bytes_.size(); }
  /// The file the bytes came from, for messages.
  const std::string& source() const { return source_; }
  [[noreturn]] void fail(const std::string& expected) const {
    throw StateError(source_ + ": not a checkpoint this build can resume: expected " + expected + " at byte " +
                     std::to_string(at_) + " of " + std::to_string(bytes_.size()));
  }

 private:
  std::uint64_t peekLength() const {
    std::uint64_t n;
    std::memcpy(&n, bytes_.data() + at_, sizeof n);
    return n;
  }
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) fail(std::to_string(n) + " more bytes");
  }
  std::string bytes_;
  std::string source_;
  std::size_t at_ = 0;
};

}  // namespace gc
