#pragma once
/// @file hdf5_trajectory.h
/// Trajectories in HDF5 files (docs/trajectory_files.md): one 1-D float64 dataset per column of
/// HalfCarColumns, named exactly as the CSV column, with a string attribute `units`
/// (ColumnUnit); the datasets are chunked (kHdf5ChunkRows rows) and extendible, and the
/// samples go through a row buffer of one chunk, so memory does not grow with the horizon.
///
/// A file is written under a temporary name in its folder (PATH.tmpPID, as AtomicFile does) and
/// renamed onto PATH by Commit(); destroyed without Commit (an error, an exception), the writer
/// removes the temporary. Failures are OutputError naming the file (the CLI's exit code 4).
///
/// libhdf5 (Debian's serial build, C API) is private to this layer's sources: no HDF5 type
/// appears here. The serial library is not thread-safe, so every call into it holds one
/// process-wide mutex: writers on different threads are safe, and serialised.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "suspsim/base/blocks.h"
#include "suspsim/scenario/scenario.h"
#include "suspsim/simulation/trajectory.h"
#include "suspsim/simulation/trajectory_columns.h"

namespace suspsim {

/// Rows per chunk of every dataset, and the size of the writers' row buffer.
inline constexpr std::size_t kHdf5ChunkRows = 4096;

/// An attribute of a file or a group: a string (stored as variable-length UTF-8, which h5py
/// reads as str), an integer (int64) or a number (float64).
struct Hdf5Attribute {
  std::string name;
  std::variant<std::string, std::int64_t, double> value;
};
using Hdf5Attributes = std::vector<Hdf5Attribute>;

/// The attributes that name one case: `scenario`, `controller` and `fault` ("on" when the
/// scenario has a fault, a window of the schedule or of a full-car corner, else "off").
Hdf5Attributes CaseAttributes(const Scenario& scenario);

namespace detail {
class Hdf5File;
class Hdf5ColumnGroup;
}  // namespace detail

/// Streams rows of named columns into PATH, as Hdf5TrajectoryWriter streams the half car's
/// samples: the quarter and the full car's trajectories (their columns, vehicle_columns.h, the
/// same names as their CSV), one dataset per column with its `units`.
class Hdf5RowWriter {
 public:
  /// Creates the temporary file and writes the attributes. Throws OutputError.
  Hdf5RowWriter(const std::filesystem::path& path, std::vector<std::string> columns,
                const Hdf5Attributes& attributes);
  ~Hdf5RowWriter();
  Hdf5RowWriter(const Hdf5RowWriter&) = delete;
  Hdf5RowWriter& operator=(const Hdf5RowWriter&) = delete;

  /// Creates the datasets, chunked for `num_samples` rows (0: unknown). Throws OutputError, and
  /// std::logic_error for a column without a unit rule (column_units.h).
  void Begin(long long num_samples);
  /// Begin with these columns in place of the constructor's (names known only at the start).
  void Begin(std::vector<std::string> columns, long long num_samples);
  /// One row, a value per column in the order of the columns given (to the constructor or to
  /// Begin).
  void Add(std::span<const double> row);
  /// Writes what is buffered, closes the file and renames it into place.
  void Commit();

 private:
  std::vector<std::string> columns_;
  std::unique_ptr<detail::Hdf5File> file_;
  std::unique_ptr<detail::Hdf5ColumnGroup> group_;
};

/// Streams samples into PATH: the root group holds `attributes` and `suspsim_version`, and one
/// dataset per column. A sample consumer like TrajectoryCsvWriter: Begin, Consume per sample,
/// then Commit() puts the file in place.
class Hdf5TrajectoryWriter final : public SampleSink {
 public:
  /// Creates the temporary file and writes the attributes. Throws OutputError.
  Hdf5TrajectoryWriter(const std::filesystem::path& path, HalfCarColumns columns,
                       const Hdf5Attributes& attributes);
  ~Hdf5TrajectoryWriter() override;
  Hdf5TrajectoryWriter(const Hdf5TrajectoryWriter&) = delete;
  Hdf5TrajectoryWriter& operator=(const Hdf5TrajectoryWriter&) = delete;

  /// Creates the datasets (the controller's signal columns come from `info`).
  void Begin(const StreamInfo& info) override;
  void Consume(const Sample& s) override;
  /// Writes what is buffered, closes the file and renames it into place.
  void Commit();

 private:
  HalfCarColumns columns_;
  Hdf5RowWriter rows_;
  std::vector<double> row_;  ///< one sample's values, reused
};

/// A stored trajectory as an HDF5 file at `path`: what an Hdf5TrajectoryWriter given its
/// samples writes. `columns` gets the trajectory's signal names.
void WriteTrajectoryHdf5(const std::filesystem::path& path, const Trajectory& trajectory,
                         HalfCarColumns columns, const Hdf5Attributes& attributes);

/// One HDF5 file of many trajectories, each in a group of its own (the sweep's
/// trajectories.h5): groups are added one at a time, then Commit() renames the complete file
/// into place.
class Hdf5TrajectoryArchive {
 public:
  /// Creates the temporary file with `attributes` and `suspsim_version` on its root group.
  Hdf5TrajectoryArchive(const std::filesystem::path& path, const Hdf5Attributes& attributes);
  ~Hdf5TrajectoryArchive();
  Hdf5TrajectoryArchive(const Hdf5TrajectoryArchive&) = delete;
  Hdf5TrajectoryArchive& operator=(const Hdf5TrajectoryArchive&) = delete;

  /// Adds the group `name` ("a/b": b inside the existing group a) with `attributes` and no
  /// datasets. Throws OutputError, also when the group exists.
  void AddGroup(std::string_view name, const Hdf5Attributes& attributes);
  /// Adds the group `name` with `attributes` and one dataset per column of `trajectory`.
  void AddTrajectory(std::string_view name, const Hdf5Attributes& attributes,
                     const Trajectory& trajectory, HalfCarColumns columns);
  void Commit();

 private:
  std::unique_ptr<detail::Hdf5File> file_;
};

}  // namespace suspsim
