#pragma once
// The fuzzer's input, read front to back. Every value is little-endian and of fixed width (the
// encoder, encode_seed.py, writes the same layout); past the end of the input every read gives zero
// bytes, so any input decodes. Lists carry their length first: a u8 count of elements (F, D, I, U)
// or a u16 count of bytes (B).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <tuple>
#include <vector>

namespace swgl::fuzz {

class Input {
  public:
    Input(const uint8_t* data, size_t size) : data_(data), size_(size) {}

    bool done() const { return position_ >= size_; }

    // One value of an arithmetic type, as many bytes as the type holds.
    template <class T> T get() {
        unsigned char bytes[sizeof(T)] = {};
        copyOut(bytes, sizeof(T));
        T value;
        std::memcpy(&value, bytes, sizeof(T));
        return value;
    }

    // Several values, read left to right (a braced list fixes the order of evaluation).
    template <class... T> std::tuple<T...> args() { return std::tuple<T...>{get<T>()...}; }

    // A u8 count, then that many values.
    template <class T> std::vector<T> list() {
        std::vector<T> values(get<uint8_t>());
        for (T& value : values)
            value = get<T>();
        return values;
    }

    // A u16 byte count, then the bytes.
    std::vector<uint8_t> blob() {
        std::vector<uint8_t> bytes(get<uint16_t>());
        copyOut(bytes.data(), bytes.size());
        return bytes;
    }

  private:
    void copyOut(unsigned char* out, size_t count) {
        if (count == 0) return; // an empty list's storage may be null
        const size_t available = position_ < size_ ? std::min(count, size_ - position_) : 0;
        if (available) std::memcpy(out, data_ + position_, available);
        std::memset(out + available, 0, count - available);
        position_ += count;
    }

    const uint8_t* data_;
    size_t size_;
    size_t position_ = 0;
};

} // namespace swgl::fuzz
