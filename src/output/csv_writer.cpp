#include "output/csv_writer.hpp"

#include "output/new_file.hpp"
#include "output/number_format.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace gc {

CsvWriter::CsvWriter(std::string path, const std::vector<std::string>& columns)
    : path_(std::move(path)), columns_(columns.size()) {
  file_ = createNewFile(path_ + ".part");  // a new file: a link planted there is refused, not followed
  for (const auto& c : columns) *this << c;
  endRow();
}

CsvWriter::CsvWriter(std::string path, const std::vector<std::string>& columns, long long bytes)
    : path_(std::move(path)), columns_(columns.size()) {
  file_ = reopenOwnFile(path_ + ".part", bytes);
}

long long CsvWriter::bytesWritten() {
  if (field_ != 0) throw std::logic_error(path_ + ": bytesWritten inside a row");
  if (std::fflush(file_) != 0) throw std::runtime_error("writing " + path_ + ".part failed: " + std::strerror(errno));
  return std::ftell(file_);
}

CsvWriter::~CsvWriter() {
  if (file_) std::fclose(file_);  // left as .part: incomplete
}

void CsvWriter::separator() {
  if (field_++ > 0) std::fputc(',', file_);
}

CsvWriter& CsvWriter::operator<<(double v) {
  separator();
  // The shortest text that reads back to v ("0.1", not "0.10000000000000001").
  std::fputs(shortestNumber(v).c_str(), file_);
  return *this;
}

CsvWriter& CsvWriter::operator<<(long long v) {
  separator();
  std::fprintf(file_, "%lld", v);
  return *this;
}

CsvWriter& CsvWriter::operator<<(const std::string& v) {
  separator();
  if (v.find_first_of(",\"\n") == std::string::npos) {
    std::fputs(v.c_str(), file_);
  } else {
    std::fputc('"', file_);
    for (char ch : v) {
      if (ch == '"') std::fputc('"', file_);
      std::fputc(ch, file_);
    }
    std::fputc('"', file_);
  }
  return *this;
}

CsvWriter& CsvWriter::empty() {
  separator();
  return *this;
}

void CsvWriter::endRow() {
  if (field_ != columns_)
    throw std::logic_error(path_ + ": a row of " + std::to_string(field_) + " fields for " +
                           std::to_string(columns_) + " columns");
  std::fputc('\n', file_);
  field_ = 0;
}

void CsvWriter::commit() {
  if (!file_) return;
  bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  int error = ok ? 0 : errno;
  if (std::fclose(file_) != 0 && ok) ok = false, error = errno;
  file_ = nullptr;
  // The reason, e.g. "No space left on device".
  if (!ok) throw std::runtime_error("writing " + path_ + ".part failed: " + std::strerror(error ? error : EIO));
  renameIntoPlace(path_ + ".part", path_);
}

void writeFileAtomically(const std::string& path, const std::string& text, FileSync sync) {
  const std::string part = path + ".part";
  std::FILE* f = createNewFile(part);
  bool ok = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0 &&
            (sync == FileSync::None || ::fsync(fileno(f)) == 0);
  int error = ok ? 0 : errno;
  if (std::fclose(f) != 0 && ok) ok = false, error = errno;
  if (!ok) throw std::runtime_error("writing " + part + " failed: " + std::strerror(error ? error : EIO));
  renameIntoPlace(part, path);
}

}  // namespace gc
