#pragma once
/// @file
/// A work item's result as bytes, bit for bit: doubles and integers are copied as their object
/// representation (every node of one job runs the same binary on the same architecture), strings
/// with their length. A result that travels between ranks reads back to the same bits, so the
/// outputs written from it are byte-identical to a single-process run.

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace dynlift {

/// Appends values to a byte string.
class ByteWriter {
 public:
  /// Appends a trivially copyable value (double, int, bool, enum) as its bytes.
  /// @param v the value.
  /// @return *this.
  template <typename T>
  ByteWriter& put(const T& v) {
    static_assert(std::is_trivially_copyable<T>::value, "put() copies bytes");
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
  /// Appends a string: its length (64 bits), then its bytes.
  /// @param s the string.
  /// @return *this.
  ByteWriter& putString(const std::string& s) {
    put<std::uint64_t>(s.size());
    bytes_ += s;
    return *this;
  }
  /// @return the bytes so far.
  const std::string& bytes() const { return bytes_; }
  /// @return the bytes, moved out.
  std::string take() { return std::move(bytes_); }

 private:
  std::string bytes_;
};

/// Reads back what a ByteWriter wrote, in the same order.
class ByteReader {
 public:
  /// @param bytes the bytes (must outlive the reader).
  explicit ByteReader(const std::string& bytes) : bytes_(bytes) {}
  /// @return the next trivially copyable value.
  /// @throws std::runtime_error when fewer bytes are left than the value needs.
  template <typename T>
  T get() {
    static_assert(std::is_trivially_copyable<T>::value, "get() copies bytes");
    need(sizeof(T));
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  /// @return the next string.
  /// @throws std::runtime_error when the bytes end early.
  std::string getString() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s = bytes_.substr(at_, n);
    at_ += n;
    return s;
  }
  /// @return true when every byte was read.
  bool atEnd() const { return at_ == bytes_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > bytes_.size() - at_) throw std::runtime_error("work result: truncated bytes");
  }
  const std::string& bytes_;
  std::size_t at_ = 0;
};

}  // namespace dynlift
