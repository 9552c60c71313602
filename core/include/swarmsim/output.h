// swarmsim/output.h — writing files into the run directory, atomically.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace swarmsim {

// a run file that could not be written (a full disk, a removed folder): not bad input and not
// a bug, exit code 1 with the reason
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// writes CONTENT to PATH through a temporary file in the same folder and a rename, so a reader
// (or a killed run) never sees a half-written file: every write, the fsync and the close are
// checked, and on any failure the temporary file is removed and OutputError thrown.
void writeFileAtomic(const std::filesystem::path& path, std::string_view content);

// shortest text that reads back to the same double ("" for NaN, which means "undefined")
std::string formatNumber(double value);

// the run directory as plugins see it
class RunOutput {
 public:
  virtual ~RunOutput() = default;
  virtual const std::filesystem::path& dir() const = 0;
  // a value for run.json's "results" object; nullopt is written as null
  virtual void setResult(const std::string& key, std::optional<double> value) = 0;
};

// a CSV file with a header row, kept in memory and rewritten atomically on flush(), so a killed
// run leaves the rows of the last flush, never a half row.
class CsvFile {
 public:
  CsvFile(std::filesystem::path path, std::vector<std::string> header);
  // one row; each cell is already text (use formatNumber; "" for an undefined value)
  void addRow(const std::vector<std::string>& cells);
  void flush() const;
  size_t rows() const { return rows_; }
  const std::string& text() const { return text_; }

 private:
  std::filesystem::path path_;
  size_t columns_;
  size_t rows_ = 0;
  std::string text_;
};

}  // namespace swarmsim
