#pragma once
// Reading the project's HDF5 files back in tests, through the libhdf5 C API directly (not
// through the writer's code): members of a group in creation order, float64 datasets, string
// attributes, the chunk layout.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace suspsim::testing {

/// An HDF5 file opened read-only; throws std::runtime_error when it cannot be opened.
class Hdf5Reader {
 public:
  explicit Hdf5Reader(const std::filesystem::path& path);
  ~Hdf5Reader();
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  /// The names of the members of `group` ("/" the root), in creation order when the group
  /// tracks it, else by name.
  std::vector<std::string> Members(const std::string& group) const;
  /// A 1-D float64 dataset ("/a/b/t_s").
  std::vector<double> Doubles(const std::string& dataset) const;
  /// A string attribute of an object (std::nullopt when it has none of that name).
  std::optional<std::string> TextAttribute(const std::string& object,
                                           const std::string& name) const;
  std::optional<std::int64_t> IntegerAttribute(const std::string& object,
                                               const std::string& name) const;
  std::optional<double> NumberAttribute(const std::string& object, const std::string& name) const;
  /// Chunk rows of a 1-D chunked dataset, and whether it can grow without limit.
  struct Layout {
    std::int64_t chunk_rows{0};
    bool unlimited{false};
  };
  Layout DatasetLayout(const std::string& dataset) const;

 private:
  std::int64_t file_;
};

}  // namespace suspsim::testing
