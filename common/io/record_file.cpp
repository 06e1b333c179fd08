#include "common/io/record_file.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "common/io/crc32.hpp"

namespace aero::io {

namespace {

constexpr char kMagic[9] = "AEROREC1";
constexpr char kEnd[9] = "AERO.END";
constexpr std::uint32_t kVersion = 1;
constexpr std::uint32_t kByteOrder = 0x01020304u;
constexpr std::size_t kMaxName = 255;
constexpr std::size_t kTrailer = 4 + 8 + 4 + 8;  // end of records, length, CRC, end mark

const char* type_name(RecordType t) {
  switch (t) {
    case RecordType::int64: return "an integer";
    case RecordType::float64: return "a number";
    case RecordType::text: return "a text";
    case RecordType::float64_array: return "an array of numbers";
  }
  return "an unknown type";
}

/// The formats this tool wrote before record files: 8-byte marks at the start or at the end.
std::string old_format(const std::string& d) {
  struct Old {
    const char* mark;
    bool at_end;
    const char* what;
  };
  static const Old kOld[] = {{"AEFLCKP1", false, "fluid checkpoint or steady flow (version 1)"},
                             {"AEFLCKP2", false, "fluid checkpoint or steady flow (version 2)"},
                             {"AEROCPL1", false, "coupler checkpoint"},
                             {"RTSHCKP1", false, "structure checkpoint"},
                             {"AEROSNC1", true, "structure_node checkpoint"}};
  for (const auto& o : kOld) {
    if (d.size() < 8) break;
    if (!o.at_end && std::memcmp(d.data(), o.mark, 8) == 0) return o.what;
    if (o.at_end && d.size() >= 56 && std::memcmp(d.data() + d.size() - 56, o.mark, 8) == 0) return o.what;
  }
  return "";
}

}  // namespace

RecordWriter::RecordWriter(const std::string& path, std::string_view kind) : file_(path) {
  bytes(kMagic, 8);
  bytes(&kVersion, 4);
  bytes(&kByteOrder, 4);
  const auto n = static_cast<std::uint32_t>(kind.size());
  bytes(&n, 4);
  bytes(kind.data(), kind.size());
}

void RecordWriter::bytes(const void* p, std::size_t n) {
  file_.write(p, n);
  crc_ = crc32(p, n, crc_);
  length_ += n;
}

void RecordWriter::header(std::string_view name, RecordType type, std::uint64_t size) {
  if (name.empty() || name.size() > kMaxName)
    throw std::invalid_argument("record name '" + std::string(name) + "': 1 to 255 bytes");
  if (!names_.emplace(std::string(name), 0).second)
    throw std::invalid_argument("record '" + std::string(name) + "' written twice to " + file_.path());
  const auto n = static_cast<std::uint32_t>(name.size());
  const auto t = static_cast<std::uint32_t>(type);
  bytes(&n, 4);
  bytes(name.data(), name.size());
  bytes(&t, 4);
  bytes(&size, 8);
}

void RecordWriter::put(std::string_view name, std::int64_t value) {
  header(name, RecordType::int64, 8);
  bytes(&value, 8);
}

void RecordWriter::put(std::string_view name, double value) {
  header(name, RecordType::float64, 8);
  bytes(&value, 8);
}

void RecordWriter::put_text(std::string_view name, std::string_view value) {
  header(name, RecordType::text, value.size());
  bytes(value.data(), value.size());
}

void RecordWriter::put_array(std::string_view name, const double* data, std::size_t n) {
  header(name, RecordType::float64_array, 8 * static_cast<std::uint64_t>(n));
  bytes(data, 8 * n);
}

void RecordWriter::commit() {
  const std::uint32_t zero = 0;
  bytes(&zero, 4);
  const std::uint64_t length = length_;
  bytes(&length, 8);
  const std::uint32_t crc = crc_;
  file_.write(&crc, 4);
  file_.write(kEnd, 8);
  file_.commit();
}

void RecordFile::fail(const std::string& what) const {
  throw FileError(path_, what + (remedy_.empty() ? "" : "; " + remedy_));
}

RecordFile RecordFile::read(const std::string& path, std::string_view kind, std::string remedy) {
  RecordFile r;
  r.path_ = path;
  r.remedy_ = std::move(remedy);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) r.fail("no such file");
  {
    std::ifstream f(path, std::ios::binary);
    if (!f) r.fail("cannot be opened for reading");
    r.data_.assign(std::istreambuf_iterator<char>(f), {});
    if (f.bad()) r.fail("cannot be read");
  }
  const std::string& d = r.data_;
  if (d.size() < 8 || std::memcmp(d.data(), kMagic, 8) != 0) {
    const std::string old = old_format(d);
    if (!old.empty())
      r.fail("a " + old + " in the format of an earlier version of this tool, without a checksum: it is no longer "
                          "read. Regenerate it with this version (run the case again from the start, or leave [fluid] "
                          "steady_start_file empty so that the steady flow is computed again)");
    r.fail("not a file of this tool (no AEROREC1 mark at its start)");
  }
  const std::size_t min_size = 8 + 4 + 4 + 4 + kTrailer;
  if (d.size() < min_size) r.fail("cut off (" + std::to_string(d.size()) + " bytes)");
  if (std::memcmp(d.data() + d.size() - 8, kEnd, 8) != 0)
    r.fail("cut off or damaged (no AERO.END mark at its end; " + std::to_string(d.size()) + " bytes)");
  std::uint32_t version, order, stored_crc;
  std::uint64_t length;
  std::memcpy(&version, d.data() + 8, 4);
  std::memcpy(&order, d.data() + 12, 4);
  std::memcpy(&length, d.data() + d.size() - 20, 8);
  std::memcpy(&stored_crc, d.data() + d.size() - 12, 4);
  if (order != kByteOrder) r.fail("written on a machine of the other byte order");
  if (length != d.size() - 20)
    r.fail("its length (" + std::to_string(d.size()) + " bytes) is not the one written (" + std::to_string(length + 20) +
           "): bytes were added or removed");
  const std::uint32_t crc = crc32(d.data(), d.size() - 12);
  if (crc != stored_crc) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "stored 0x%08x, computed 0x%08x", stored_crc, crc);
    r.fail(std::string("checksum mismatch (") + buf + "): the file was changed or damaged after it was written");
  }
  if (version != kVersion)
    r.fail("record-file version " + std::to_string(version) + ", this build reads version " + std::to_string(kVersion));
  // The structure (consistent with the checksum, but written by another build, perhaps).
  std::size_t at = 16;
  const std::size_t end = d.size() - kTrailer + 4;  // just after the u32 0 that ends the records
  auto take = [&](std::size_t n, const char* what) {
    if (n > end - at) r.fail(std::string("malformed: ") + what + " runs past the end of the records");
    const std::size_t p = at;
    at += n;
    return p;
  };
  auto u32 = [&](const char* what) {
    std::uint32_t v;
    std::memcpy(&v, d.data() + take(4, what), 4);
    return v;
  };
  const std::uint32_t kind_len = u32("the kind");
  if (kind_len > kMaxName) r.fail("malformed: a kind of " + std::to_string(kind_len) + " bytes");
  r.kind_.assign(d.data() + take(kind_len, "the kind"), kind_len);
  if (!kind.empty() && r.kind_ != kind) r.fail("a " + r.kind_ + " file, not a " + std::string(kind));
  for (;;) {
    const std::uint32_t n = u32("a record name");
    if (n == 0) break;
    if (n > kMaxName) r.fail("malformed: a record name of " + std::to_string(n) + " bytes");
    std::string name(d.data() + take(n, "a record name"), n);
    const std::uint32_t type = u32("a record type");
    if (type < 1 || type > 4) r.fail("malformed: record '" + name + "' of unknown type " + std::to_string(type));
    std::uint64_t size;
    std::memcpy(&size, d.data() + take(8, "a record size"), 8);
    if (size > end - at) r.fail("malformed: record '" + name + "' runs past the end of the records");
    const auto t = static_cast<RecordType>(type);
    if ((t == RecordType::int64 || t == RecordType::float64) && size != 8)
      r.fail("malformed: record '" + name + "' of " + std::to_string(size) + " bytes");
    if (t == RecordType::float64_array && size % 8 != 0)
      r.fail("malformed: array '" + name + "' of " + std::to_string(size) + " bytes");
    const std::size_t off = take(static_cast<std::size_t>(size), "a record");
    if (!r.records_.emplace(name, Entry{t, off, static_cast<std::size_t>(size)}).second)
      r.fail("malformed: record '" + name + "' twice");
  }
  if (at != end) r.fail("malformed: " + std::to_string(end - at) + " bytes after the records");
  return r;
}

const RecordFile::Entry& RecordFile::entry(std::string_view name, RecordType type) const {
  const auto it = records_.find(name);
  if (it == records_.end()) fail("no record '" + std::string(name) + "' (written by another version of this tool?)");
  if (it->second.type != type)
    fail("record '" + std::string(name) + "' is " + type_name(it->second.type) + ", not " + type_name(type));
  return it->second;
}

std::int64_t RecordFile::integer(std::string_view name) const {
  std::int64_t v;
  std::memcpy(&v, data_.data() + entry(name, RecordType::int64).offset, 8);
  return v;
}

double RecordFile::real(std::string_view name) const {
  double v;
  std::memcpy(&v, data_.data() + entry(name, RecordType::float64).offset, 8);
  return v;
}

std::string RecordFile::text(std::string_view name) const {
  const Entry& e = entry(name, RecordType::text);
  return data_.substr(e.offset, e.size);
}

std::vector<double> RecordFile::reals(std::string_view name, long long n) const {
  const Entry& e = entry(name, RecordType::float64_array);
  const std::size_t have = e.size / 8;
  if (n >= 0 && have != static_cast<std::size_t>(n))
    fail("array '" + std::string(name) + "' has " + std::to_string(have) + " entries, this case needs " +
         std::to_string(n));
  std::vector<double> v(have);
  if (have > 0) std::memcpy(v.data(), data_.data() + e.offset, e.size);
  return v;
}

void RecordFile::reals_into(std::string_view name, double* out, std::size_t n) const {
  const Entry& e = entry(name, RecordType::float64_array);
  if (e.size / 8 != n)
    fail("array '" + std::string(name) + "' has " + std::to_string(e.size / 8) + " entries, this case needs " +
         std::to_string(n));
  if (n > 0) std::memcpy(out, data_.data() + e.offset, e.size);
}

RecordFile RecordFile::read_any(const std::string& path, std::string remedy) {
  return read(path, "", std::move(remedy));
}

}  // namespace aero::io
