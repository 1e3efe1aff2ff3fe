#pragma once
// HDF5 series files: the gauge and grid samples of a run, one row per sample time.
//
// A SeriesFile holds datasets whose first dimension grows by one row per append (the
// rest of the shape is fixed: a scalar per row, a gauge column, an nz x nx grid). They are
// chunked and deflate-compressed. The file is written in HDF5's single-writer /
// multiple-reader (SWMR) mode, whose ordered metadata writes keep the file readable at
// any moment: a run killed mid-way leaves a file that opens and holds every row up to
// its last flush().
//
// Errors (unwritable folder, full disk, a missing dataset on reading) throw
// SeriesFileError naming the file, the dataset and what failed. HDF5's own error
// printing is switched off.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace surfsph::grid {

class SeriesFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How a dataset is stored on disk (rows are always given as doubles or bytes in memory).
class SeriesReader;

enum class Storage { float64, float32, uint8 };

class SeriesFile {
 public:
  // Creates (truncates) `file`. Declare every dataset and attribute, then call
  // start_appending(); after that only append() and flush() are allowed (SWMR).
  explicit SeriesFile(const std::filesystem::path& file);
  ~SeriesFile();  // flushes and closes; never throws
  SeriesFile(SeriesFile&&) noexcept;
  SeriesFile& operator=(SeriesFile&&) noexcept;

  // A growing dataset at `path` ("gauges/G1/eta_top"; groups are created as needed) with
  // rows of shape `row_shape` ({} for a scalar per row, {K}, {nz, nx}). `units` is stored
  // as the string attribute "units". Returns the handle append() takes.
  int add_series(const std::string& path, const std::vector<std::size_t>& row_shape, Storage storage,
                 const std::string& units);
  // A fixed dataset written once (coordinates such as a gauge's node heights).
  void add_array(const std::string& path, const std::vector<std::size_t>& shape, const std::vector<double>& values,
                 const std::string& units);
  // Attributes on a group or dataset ("" or "/" is the root); groups are created as needed.
  void set_attribute(const std::string& path, const std::string& name, double value);
  void set_attribute(const std::string& path, const std::string& name, const std::vector<double>& values);
  void set_attribute(const std::string& path, const std::string& name, const std::string& value);

  void start_appending();
  // Appends one row (as many values as the row shape holds).
  void append(int series, const double* row);
  void append(int series, const std::uint8_t* row);
  // Continuing a run: appends the first `rows` rows of every series of this file from the
  // same-named datasets of `old` (an earlier file of the same layout; float32 and uint8
  // values come back exactly). Throws if `old` lacks a series or holds fewer rows.
  void replay(const SeriesReader& old, std::size_t rows);
  // Makes every appended row durable for readers and for a crash after this call.
  void flush();
  void close();

  std::size_t rows(int series) const;
  const std::filesystem::path& file() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Reading back (the export command, the analysis layer, the tests).
struct SeriesData {
  std::vector<std::size_t> shape;  // shape[0] = rows for a series
  std::vector<double> values;      // row-major, converted to double
  std::string units;
};

class SeriesReader {
 public:
  explicit SeriesReader(const std::filesystem::path& file);  // throws SeriesFileError
  ~SeriesReader();
  SeriesReader(SeriesReader&&) noexcept;

  bool has(const std::string& path) const;
  SeriesData read(const std::string& path) const;
  // Names of the members (groups and datasets) of a group, sorted.
  std::vector<std::string> members(const std::string& group) const;
  double attribute_number(const std::string& path, const std::string& name) const;
  std::vector<double> attribute_numbers(const std::string& path, const std::string& name) const;
  std::string attribute_string(const std::string& path, const std::string& name) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace surfsph::grid
