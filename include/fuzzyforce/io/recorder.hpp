#pragma once
/// \file recorder.hpp
/// timeseries.csv: one row per output sample. Rows are buffered in memory sized at configure
/// (push() is noexcept and allocation-free) and written outside the simulation step by flush().
/// The file is written under a temporary name and renamed when closed, so an interrupted run
/// never leaves a half file under the final name. Numbers use the shortest form that reads back
/// to the same double.

#include <cstdio>
#include <string>
#include <vector>

#include "fuzzyforce/sim/simulator.hpp"

namespace fuzzyforce {

/// The contract columns, in order; extra columns follow (rule strengths, then diagnostics).
const std::vector<std::string>& contract_columns();

class Recorder {
 public:
  /// \param[in] path final file name; \param[in] strength_names extra columns of the controller;
  /// \param[in] capacity rows buffered before flush() must be called. Throws std::runtime_error
  /// when the temporary file cannot be created.
  Recorder(std::string path, std::vector<std::string> strength_names, std::size_t capacity);
  ~Recorder();
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  /// Buffer one row. Returns false (and drops nothing already buffered) when the buffer is full;
  /// call flush() and push again.
  bool push(const SimSample& s) noexcept;
  bool full() const noexcept { return rows_ == capacity_; }
  /// Write the buffered rows. Throws std::runtime_error on an I/O error.
  void flush();
  /// Flush, close and rename to the final name. Throws std::runtime_error on an I/O error.
  void close();
  /// The column names of this recorder.
  const std::vector<std::string>& columns() const noexcept { return columns_; }

 private:
  std::string path_, tmp_path_;
  std::vector<std::string> columns_;
  std::size_t n_strengths_;
  std::size_t capacity_, rows_ = 0;
  std::vector<double> buf_;
  std::FILE* file_ = nullptr;
  std::string line_;
};

/// Write `text` to `path` atomically (temporary name in the same folder, then rename).
/// Throws std::runtime_error naming the file on failure.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace fuzzyforce
