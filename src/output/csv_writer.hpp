// CSV files that never look complete before they are: rows go to "<name>.part", and commit()
// renames it to <name>. A run that stops early leaves only the .part file.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace gc {

/// The most rows a run may plan to write to one CSV file (checked before it runs: a file of 1e7
/// rows is about 1 GB, more than any plot or analysis of one run needs).
inline constexpr double kMaxOutputRows = 1e7;

class CsvWriter {
 public:
  /// Opens <path>.part and writes the header; throws std::runtime_error if it cannot.
  CsvWriter(std::string path, const std::vector<std::string>& columns);
  /// Goes on writing the <path>.part of a stopped run after its first `bytes` bytes (a checkpoint's
  /// bytesWritten()); no header.
  CsvWriter(std::string path, const std::vector<std::string>& columns, long long bytes);
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;

  /// Appends one field to the current row, in the shortest form that reads back exactly.
  CsvWriter& operator<<(double v);
  CsvWriter& operator<<(long long v);
  CsvWriter& operator<<(int v) { return *this << static_cast<long long>(v); }
  CsvWriter& operator<<(const std::string& v);
  CsvWriter& operator<<(const char* v) { return *this << std::string(v); }
  /// An empty field (a value that is undefined, e.g. I(t) before the front moves).
  CsvWriter& empty();
  /// Ends the row; throws if its field count differs from the header's.
  void endRow();

  /// Flushes, closes and renames <path>.part to <path>.
  void commit();

  const std::string& path() const { return path_; }
  /// Flushes and returns the bytes in <path>.part so far (at a row's end).
  long long bytesWritten();

 private:
  void separator();
  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t columns_ = 0;
  std::size_t field_ = 0;
};

/// Whether a file is on disk (fsync) before it is renamed into place: for a file whose loss in a
/// crash would cost more than the time fsync takes (a checkpoint).
enum class FileSync { None, ToDisk };

/// Writes `text` to <path>.part and renames it to <path>.
void writeFileAtomically(const std::string& path, const std::string& text, FileSync sync = FileSync::None);

}  // namespace gc
