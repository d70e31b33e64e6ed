// Trajectories in HDF5 through the serial libhdf5 C API (hdf5_trajectory.h). Every function of
// the public classes takes the one mutex before it calls the library; the helpers below assume
// it is held.

#include "suspsim/io/hdf5_trajectory.h"

#include <algorithm>
#include <mutex>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fmt/format.h>
#include <unistd.h>

#include "hdf5_api.h"
#include "suspsim/control/controller_config.h"
#include "suspsim/io/column_units.h"
#include "suspsim/simulation/csv_writer.h"

#ifndef SUSPSIM_VERSION
#error "SUSPSIM_VERSION must be defined by the build (src/CMakeLists.txt)"
#endif

namespace suspsim {
namespace detail {
namespace {

namespace fs = std::filesystem;

/// The serial library keeps global state (identifiers, caches, the error stack) without locks.
std::mutex& Hdf5Mutex() {
  static std::mutex mutex;
  return mutex;
}

/// By default the library prints its error stack to stderr; here a failed call is an
/// OutputError with a message of its own.
void SilenceErrorStack() {
  static std::once_flag once;
  std::call_once(once, [] { Hdf5().H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); });
}

/// An HDF5 identifier, closed by the function that matches its kind.
class Id {
 public:
  using CloseFunction = herr_t (*)(hid_t);
  Id(hid_t id, CloseFunction close) noexcept : id_(id), close_(close) {}
  Id(Id&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}
  Id& operator=(Id&&) = delete;
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { Close(); }

  bool valid() const noexcept { return id_ >= 0; }
  hid_t get() const noexcept { return id_; }
  /// Closes now; false when the library reports an error (e.g. a failed flush of a file).
  bool Close() noexcept {
    if (id_ < 0) return true;
    const herr_t status = close_(id_);
    id_ = H5I_INVALID_HID;
    return status >= 0;
  }

 private:
  hid_t id_;
  CloseFunction close_;
};

/// Objects created with `properties` carry no time stamps, so that the same trajectory gives
/// the same bytes whenever it is written.
bool SetNoTimes(hid_t properties) { return Hdf5().H5Pset_obj_track_times(properties, false) >= 0; }

/// Members of a group created with `properties` are listed in creation order (h5py iterates
/// such a group in that order too), so the datasets keep the CSV's column order.
bool SetCreationOrder(hid_t properties) {
  return Hdf5().H5Pset_link_creation_order(properties,
                                           H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED) >= 0;
}

/// The smallest chunk that holds `rows` rows, at most kHdf5ChunkRows (a short run does not
/// fill a file with empty chunk space; 0 rows: the full size).
hsize_t ChunkRowsFor(long long rows) {
  if (rows <= 0) return kHdf5ChunkRows;
  return static_cast<hsize_t>(std::min<long long>(rows, static_cast<long long>(kHdf5ChunkRows)));
}

}  // namespace

/// The file under its temporary name, renamed onto the path by Commit(); without Commit the
/// destructor closes and removes the temporary.
class Hdf5File {
 public:
  /// `ordered_root`: the root group lists its members in creation order (the columns of a
  /// trajectory file), else by name.
  Hdf5File(fs::path path, bool ordered_root) : path_(std::move(path)) {
    SilenceErrorStack();
    tmp_ = path_;
    tmp_ += fmt::format(".tmp{}", static_cast<long>(::getpid()));
    const Id create(Hdf5().H5Pcreate(H5P_FILE_CREATE), Hdf5().H5Pclose);
    // closing the file closes whatever is still open in it, so an abandoned file is released
    const Id access(Hdf5().H5Pcreate(H5P_FILE_ACCESS), Hdf5().H5Pclose);
    if (!create.valid() || !access.valid() || !SetNoTimes(create.get()) ||
        (ordered_root && !SetCreationOrder(create.get())) ||
        Hdf5().H5Pset_fclose_degree(access.get(), H5F_CLOSE_STRONG) < 0) {
      Fail("cannot set up the HDF5 library");
    }
    file_ = Hdf5().H5Fcreate(tmp_.c_str(), H5F_ACC_TRUNC, create.get(), access.get());
    if (file_ < 0) {
      RemoveTemporary();
      Fail("cannot open for writing");
    }
  }
  ~Hdf5File() {
    if (file_ < 0) return;
    Hdf5().H5Fclose(file_);
    RemoveTemporary();
  }
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  hid_t id() const noexcept { return file_; }

  /// An OutputError naming the temporary, as AtomicFile's errors do.
  [[noreturn]] void Fail(std::string_view what) const {
    throw OutputError(fmt::format("{}: {}", tmp_.string(), what));
  }

  void Commit() {
    if (file_ < 0) throw std::logic_error("HDF5 file: committed twice");
    const bool flushed = Hdf5().H5Fflush(file_, H5F_SCOPE_GLOBAL) >= 0;
    const bool closed = Hdf5().H5Fclose(file_) >= 0;
    file_ = H5I_INVALID_HID;
    if (!flushed || !closed) {
      RemoveTemporary();
      Fail("write failed");
    }
    std::error_code ec;
    fs::rename(tmp_, path_, ec);
    if (ec) {
      RemoveTemporary();
      throw OutputError(fmt::format("{}: cannot rename into place", path_.string()));
    }
  }

 private:
  void RemoveTemporary() const noexcept {
    std::error_code ec;
    fs::remove(tmp_, ec);
  }

  fs::path path_;
  fs::path tmp_;
  hid_t file_{H5I_INVALID_HID};
};

namespace {

void WriteAttribute(const Hdf5File& file, hid_t object, const Hdf5Attribute& attribute) {
  const Id space(Hdf5().H5Screate(H5S_SCALAR), Hdf5().H5Sclose);
  if (!space.valid()) file.Fail("cannot create a dataspace");
  const auto create = [&](hid_t stored_type) {
    Id id(Hdf5().H5Acreate2(object, attribute.name.c_str(), stored_type, space.get(), H5P_DEFAULT,
                            H5P_DEFAULT),
          Hdf5().H5Aclose);
    if (!id.valid()) file.Fail(fmt::format("cannot create the attribute {}", attribute.name));
    return id;
  };
  herr_t written = -1;
  if (const auto* text = std::get_if<std::string>(&attribute.value)) {
    const Id type(Hdf5().H5Tcopy(H5T_C_S1), Hdf5().H5Tclose);
    if (!type.valid() || Hdf5().H5Tset_size(type.get(), H5T_VARIABLE) < 0 ||
        Hdf5().H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0) {
      file.Fail("cannot create a string type");
    }
    const Id id = create(type.get());
    const char* chars = text->c_str();
    written = Hdf5().H5Awrite(id.get(), type.get(), static_cast<const void*>(&chars));
  } else if (const auto* integer = std::get_if<std::int64_t>(&attribute.value)) {
    const Id id = create(H5T_STD_I64LE);
    written = Hdf5().H5Awrite(id.get(), H5T_NATIVE_INT64, integer);
  } else {
    const Id id = create(H5T_IEEE_F64LE);
    written = Hdf5().H5Awrite(id.get(), H5T_NATIVE_DOUBLE, &std::get<double>(attribute.value));
  }
  if (written < 0) file.Fail(fmt::format("cannot write the attribute {}", attribute.name));
}

void WriteAttributes(const Hdf5File& file, hid_t object, const Hdf5Attributes& attributes) {
  for (const Hdf5Attribute& a : attributes) WriteAttribute(file, object, a);
}

/// A new file whose root group holds `attributes` and the version that wrote it. Called with
/// the mutex held, so that a failure closes and removes the file under it.
std::unique_ptr<Hdf5File> OpenFile(const fs::path& path, bool ordered_root,
                                   const Hdf5Attributes& attributes) {
  auto file = std::make_unique<Hdf5File>(path, ordered_root);
  WriteAttribute(*file, file->id(), {"suspsim_version", std::string(SUSPSIM_VERSION)});
  WriteAttributes(*file, file->id(), attributes);
  return file;
}

}  // namespace

/// The datasets of one group, one per column, fed row by row through a buffer of one chunk
/// per column (column-major, so that each column is written from contiguous memory).
class Hdf5ColumnGroup {
 public:
  Hdf5ColumnGroup(const Hdf5File& file, hid_t group, const std::vector<std::string>& names,
                  hsize_t chunk_rows)
      : file_(file),
        chunk_rows_(chunk_rows),
        num_columns_(names.size()),
        rows_(names.size() * chunk_rows),
        columns_(kTransposeColumns * chunk_rows) {
    const hsize_t empty = 0;
    const hsize_t unlimited = H5S_UNLIMITED;
    const Id space(Hdf5().H5Screate_simple(1, &empty, &unlimited), Hdf5().H5Sclose);
    const Id create(Hdf5().H5Pcreate(H5P_DATASET_CREATE), Hdf5().H5Pclose);
    // Every value of a chunk is written before it is read, so no fill values are written
    // first; and a chunk is written whole, once, so it goes to the file directly rather than
    // through the chunk cache (a copy less: about 1.5 ms of 8 for a 15 s run).
    const Id access(Hdf5().H5Pcreate(H5P_DATASET_ACCESS), Hdf5().H5Pclose);
    if (!space.valid() || !create.valid() || !access.valid() ||
        Hdf5().H5Pset_chunk(create.get(), 1, &chunk_rows_) < 0 || !SetNoTimes(create.get()) ||
        Hdf5().H5Pset_fill_time(create.get(), H5D_FILL_TIME_NEVER) < 0 ||
        Hdf5().H5Pset_chunk_cache(access.get(), 0, 0, H5D_CHUNK_CACHE_W0_DEFAULT) < 0) {
      file_.Fail("cannot set up a dataset");
    }
    datasets_.reserve(names.size());
    for (const std::string& name : names) {
      const std::optional<std::string_view> unit = ColumnUnit(name);
      if (!unit) {
        throw std::logic_error(fmt::format(
            "trajectory column {} has no unit rule (ColumnUnit, column_units.h)", name));
      }
      datasets_.emplace_back(Hdf5().H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space.get(),
                                               H5P_DEFAULT, create.get(), access.get()),
                             Hdf5().H5Dclose);
      if (!datasets_.back().valid()) file_.Fail(fmt::format("cannot create the dataset {}", name));
      WriteAttribute(file_, datasets_.back().get(), {"units", std::string(*unit)});
    }
  }

  /// The value of `column` in the current row.
  void Set(std::size_t column, double value) noexcept {
    rows_[buffered_ * num_columns_ + column] = value;
  }
  /// Ends the current row; true when the buffer is full (Flush it before the next row).
  bool EndRow() noexcept { return ++buffered_ == chunk_rows_; }

  /// Extends every dataset by the buffered rows and writes them. The buffer is empty
  /// afterwards also when a write fails (the file is then abandoned, but a row that came
  /// later would not overrun the buffer).
  void Flush() {
    if (buffered_ == 0) return;
    const hsize_t start = written_;
    const hsize_t count = std::exchange(buffered_, 0);
    const hsize_t size = written_ + count;
    const Id memory(Hdf5().H5Screate_simple(1, &count, nullptr), Hdf5().H5Sclose);
    if (!memory.valid()) file_.Fail("cannot create a dataspace");
    for (std::size_t c0 = 0; c0 < num_columns_; c0 += kTransposeColumns) {
      // the rows' values of kTransposeColumns columns (one cache line of each row) gathered
      // into one contiguous stretch per column
      const std::size_t block = std::min(kTransposeColumns, num_columns_ - c0);
      for (hsize_t r = 0; r < count; ++r) {
        const double* row = &rows_[r * num_columns_ + c0];
        for (std::size_t j = 0; j < block; ++j) columns_[j * chunk_rows_ + r] = row[j];
      }
      for (std::size_t j = 0; j < block; ++j) {
        const hid_t dataset = datasets_[c0 + j].get();
        if (Hdf5().H5Dset_extent(dataset, &size) < 0) file_.Fail("cannot extend a dataset");
        const Id stored(Hdf5().H5Dget_space(dataset), Hdf5().H5Sclose);
        if (!stored.valid() ||
            Hdf5().H5Sselect_hyperslab(stored.get(), H5S_SELECT_SET, &start, nullptr, &count,
                                       nullptr) < 0 ||
            Hdf5().H5Dwrite(dataset, H5T_NATIVE_DOUBLE, memory.get(), stored.get(), H5P_DEFAULT,
                            &columns_[j * chunk_rows_]) < 0) {
          file_.Fail("write failed");
        }
      }
    }
    written_ = size;
  }

  /// Flushes and closes the datasets.
  void Close() {
    Flush();
    for (Id& dataset : datasets_) {
      if (!dataset.Close()) file_.Fail("write failed");
    }
  }

 private:
  const Hdf5File& file_;
  // Rows are buffered as they come (row after row, the stores of one sample contiguous): a
  // buffer by column took one cache line per column and sample, and between two samples the
  // integration evicts them, so a run paid a cache miss per value. A chunk is turned into
  // columns when it is written, kTransposeColumns columns (a cache line of each row) at a time.
  static constexpr std::size_t kTransposeColumns = 8;
  hsize_t chunk_rows_;
  std::size_t num_columns_;
  std::vector<double> rows_;     ///< chunk_rows x num_columns, row-major
  std::vector<double> columns_;  ///< kTransposeColumns stretches of chunk_rows
  std::vector<Id> datasets_;
  hsize_t buffered_{0};
  hsize_t written_{0};
};

namespace {

std::vector<std::string> ColumnNames(const HalfCarColumns& columns) {
  std::vector<std::string> names;
  columns.Visit(Sample{}, [&](std::string_view name, double) { names.emplace_back(name); });
  return names;
}

/// One row of `columns` for sample `s`.
void SetRow(Hdf5ColumnGroup& group, const HalfCarColumns& columns, const Sample& s) {
  std::size_t c = 0;
  columns.Visit(s, [&](std::string_view, double value) { group.Set(c++, value); });
}

/// Every sample of a stored trajectory as datasets of `group` (the root group or another).
void WriteSamples(const Hdf5File& file, hid_t group, const Trajectory& trajectory,
                  HalfCarColumns& columns) {
  columns.SetSignalNames(trajectory.signal_names);
  Hdf5ColumnGroup datasets(file, group, ColumnNames(columns),
                           ChunkRowsFor(static_cast<long long>(trajectory.samples.size())));
  for (const Sample& s : trajectory.samples) {
    SetRow(datasets, columns, s);
    if (datasets.EndRow()) datasets.Flush();
  }
  datasets.Close();
}

}  // namespace
}  // namespace detail

Hdf5Attributes CaseAttributes(const Scenario& scenario) {
  return {{"scenario", scenario.name},
          {"controller", std::string(ControllerName(scenario.controller.kind))},
          {"fault", std::string(HasFaults(scenario) ? "on" : "off")}};
}

// ---- the streaming writer ---------------------------------------------------------------------

Hdf5RowWriter::Hdf5RowWriter(const std::filesystem::path& path, std::vector<std::string> columns,
                             const Hdf5Attributes& attributes)
    : columns_(std::move(columns)) {
  const std::lock_guard lock(detail::Hdf5Mutex());
  file_ = detail::OpenFile(path, true, attributes);
}

Hdf5RowWriter::~Hdf5RowWriter() {
  const std::lock_guard lock(detail::Hdf5Mutex());
  group_.reset();
  file_.reset();
}

void Hdf5RowWriter::Begin(std::vector<std::string> columns, long long num_samples) {
  columns_ = std::move(columns);
  Begin(num_samples);
}

void Hdf5RowWriter::Begin(long long num_samples) {
  const std::lock_guard lock(detail::Hdf5Mutex());
  if (!file_) throw std::logic_error("Hdf5RowWriter: Begin after Commit");
  group_ = std::make_unique<detail::Hdf5ColumnGroup>(*file_, file_->id(), columns_,
                                                     detail::ChunkRowsFor(num_samples));
}

void Hdf5RowWriter::Add(std::span<const double> row) {
  if (!group_) throw std::logic_error("Hdf5RowWriter: Add before Begin");
  if (row.size() != columns_.size()) {
    throw std::logic_error(fmt::format("Hdf5RowWriter: a row of {} values for {} columns",
                                       row.size(), columns_.size()));
  }
  for (std::size_t c = 0; c < row.size(); ++c) group_->Set(c, row[c]);
  if (group_->EndRow()) {
    const std::lock_guard lock(detail::Hdf5Mutex());
    group_->Flush();
  }
}

void Hdf5RowWriter::Commit() {
  const std::lock_guard lock(detail::Hdf5Mutex());
  if (!group_ || !file_) throw std::logic_error("Hdf5RowWriter: Commit without Begin");
  group_->Close();
  group_.reset();
  file_->Commit();
  file_.reset();
}

Hdf5TrajectoryWriter::Hdf5TrajectoryWriter(const std::filesystem::path& path,
                                           HalfCarColumns columns, const Hdf5Attributes& attributes)
    : columns_(std::move(columns)), rows_(path, {}, attributes) {}

Hdf5TrajectoryWriter::~Hdf5TrajectoryWriter() = default;

void Hdf5TrajectoryWriter::Begin(const StreamInfo& info) {
  columns_.Begin(info);
  std::vector<std::string> names = detail::ColumnNames(columns_);
  row_.assign(names.size(), 0.0);
  rows_.Begin(std::move(names), info.num_samples);
}

void Hdf5TrajectoryWriter::Consume(const Sample& s) {
  if (row_.empty()) throw std::logic_error("Hdf5TrajectoryWriter: Consume before Begin");
  std::size_t c = 0;
  columns_.Visit(s, [&](std::string_view, double value) { row_[c++] = value; });
  rows_.Add(row_);
}

void Hdf5TrajectoryWriter::Commit() { rows_.Commit(); }

void WriteTrajectoryHdf5(const std::filesystem::path& path, const Trajectory& trajectory,
                         HalfCarColumns columns, const Hdf5Attributes& attributes) {
  const std::lock_guard lock(detail::Hdf5Mutex());
  const std::unique_ptr<detail::Hdf5File> file = detail::OpenFile(path, true, attributes);
  detail::WriteSamples(*file, file->id(), trajectory, columns);
  file->Commit();
}

// ---- the archive of many trajectories -------------------------------------------------------

Hdf5TrajectoryArchive::Hdf5TrajectoryArchive(const std::filesystem::path& path,
                                             const Hdf5Attributes& attributes) {
  const std::lock_guard lock(detail::Hdf5Mutex());
  // the root lists the groups by name: the runs in index order whatever order they finished in
  file_ = detail::OpenFile(path, false, attributes);
}

Hdf5TrajectoryArchive::~Hdf5TrajectoryArchive() {
  const std::lock_guard lock(detail::Hdf5Mutex());
  file_.reset();
}

namespace {

/// A new group of the file (its parent must exist) that lists its members in creation order
/// (a run's cases in the study's order, a case's columns in the CSV's), closed when the result
/// is destroyed.
detail::Id CreateGroup(const detail::Hdf5File& file, std::string_view name) {
  const std::string path(name);
  const detail::Id create(detail::Hdf5().H5Pcreate(H5P_GROUP_CREATE), detail::Hdf5().H5Pclose);
  if (!create.valid() || !detail::SetNoTimes(create.get()) ||
      !detail::SetCreationOrder(create.get())) {
    file.Fail("cannot set up a group");
  }
  detail::Id group(
      detail::Hdf5().H5Gcreate2(file.id(), path.c_str(), H5P_DEFAULT, create.get(), H5P_DEFAULT),
      detail::Hdf5().H5Gclose);
  if (!group.valid()) file.Fail(fmt::format("cannot create the group {}", path));
  return group;
}

}  // namespace

void Hdf5TrajectoryArchive::AddGroup(std::string_view name, const Hdf5Attributes& attributes) {
  const std::lock_guard lock(detail::Hdf5Mutex());
  if (!file_) throw std::logic_error("Hdf5TrajectoryArchive: AddGroup after Commit");
  const detail::Id group = CreateGroup(*file_, name);
  detail::WriteAttributes(*file_, group.get(), attributes);
}

void Hdf5TrajectoryArchive::AddTrajectory(std::string_view name, const Hdf5Attributes& attributes,
                                          const Trajectory& trajectory, HalfCarColumns columns) {
  const std::lock_guard lock(detail::Hdf5Mutex());
  if (!file_) throw std::logic_error("Hdf5TrajectoryArchive: AddTrajectory after Commit");
  const detail::Id group = CreateGroup(*file_, name);
  detail::WriteAttributes(*file_, group.get(), attributes);
  detail::WriteSamples(*file_, group.get(), trajectory, columns);
}

void Hdf5TrajectoryArchive::Commit() {
  const std::lock_guard lock(detail::Hdf5Mutex());
  if (!file_) throw std::logic_error("Hdf5TrajectoryArchive: committed twice");
  file_->Commit();
  file_.reset();
}

}  // namespace suspsim
