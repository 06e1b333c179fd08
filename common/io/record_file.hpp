#pragma once
// The one binary file format of the tool: every checkpoint (fluid, structure, coupler) and the
// fluid's steady-start file (steady_flow.bin) are record files. A record file is a kind (what the
// file is) and named, typed records, closed by a CRC-32 of everything before it, so that a
// flipped bit, an edited value, a cut-off or an appended file is refused with a message naming
// the file before any of its content is used. Layout (little-endian, as x86-64 and AArch64 write):
//
//   "AEROREC1"                          8 bytes, the format
//   u32 version (1) | u32 0x01020304    the byte order of the writer (refused if it differs)
//   u32 n | n bytes                     the kind, e.g. "fluid_checkpoint"
//   records, each:
//     u32 n | n bytes                   the name (1..255 bytes, unique in the file)
//     u32 type                          1 int64, 2 float64, 3 text, 4 float64 array
//     u64 size | size bytes             the value (arrays: 8 bytes an entry)
//   u32 0                               the end of the records
//   u64 length                          of the file up to here
//   u32 CRC-32 (io/crc32.hpp)           of all the bytes before it
//   "AERO.END"                          8 bytes
//
// Writing goes through io::AtomicFile (temporary file, fsync, rename, fsync of the folder).
// Reading (RecordFile::read) checks everything above first; the typed getters then check that a
// record exists, has the type asked for and, for arrays, the size. Every error is an
// io::FileError whose message names the file and ends with the caller's remedy.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "common/io/atomic_file.hpp"

namespace aero::io {

enum class RecordType : std::uint32_t { int64 = 1,
                                        float64 = 2,
                                        text = 3,
                                        float64_array = 4 };

/// Writes one record file; the records go out as they are put (no copy of large arrays).
class RecordWriter {
 public:
  /// Starts PATH (through its temporary file) with `kind`. Throws FileError.
  RecordWriter(const std::string& path, std::string_view kind);

  void put(std::string_view name, std::int64_t value);
  void put(std::string_view name, double value);
  void put_text(std::string_view name, std::string_view value);
  void put_array(std::string_view name, const double* data, std::size_t n);
  void put_array(std::string_view name, const std::vector<double>& v) { put_array(name, v.data(), v.size()); }
  /// Closes the records with the checksum and makes the file PATH. Throws FileError.
  void commit();

 private:
  void bytes(const void* p, std::size_t n);
  void header(std::string_view name, RecordType type, std::uint64_t size);
  AtomicFile file_;
  std::uint32_t crc_ = 0;
  std::uint64_t length_ = 0;
  std::map<std::string, int, std::less<>> names_;
};

/// A record file read into memory and fully checked (format, byte order, length, checksum,
/// record structure) by read(). Getters throw FileError naming the file and the record.
class RecordFile {
 public:
  /// Reads and checks `path`, which must be of `kind` ("": any). `remedy` ends every error message, e.g.
  /// "restart from another checkpoint step". Files of the formats this tool wrote before record
  /// files are refused with a message saying so.
  static RecordFile read(const std::string& path, std::string_view kind, std::string remedy);
  /// The same check for a file of any kind (the coupler checks every node's checkpoint so before
  /// a restart changes anything).
  static RecordFile read_any(const std::string& path, std::string remedy);

  [[nodiscard]] const std::string& path() const { return path_; }
  [[nodiscard]] const std::string& kind() const { return kind_; }
  [[nodiscard]] bool has(std::string_view name) const { return records_.count(name) != 0; }

  [[nodiscard]] std::int64_t integer(std::string_view name) const;
  [[nodiscard]] double real(std::string_view name) const;
  [[nodiscard]] std::string text(std::string_view name) const;
  /// The array `name`, which must have `n` entries (n < 0: any number).
  [[nodiscard]] std::vector<double> reals(std::string_view name, long long n = -1) const;
  /// Copies the array `name` of exactly `n` entries to `out`.
  void reals_into(std::string_view name, double* out, std::size_t n) const;

  /// Throws FileError "PATH: what; REMEDY".
  [[noreturn]] void fail(const std::string& what) const;

 private:
  struct Entry {
    RecordType type;
    std::size_t offset, size;
  };
  const Entry& entry(std::string_view name, RecordType type) const;
  std::string path_, kind_, remedy_, data_;
  std::map<std::string, Entry, std::less<>> records_;
};

}  // namespace aero::io
