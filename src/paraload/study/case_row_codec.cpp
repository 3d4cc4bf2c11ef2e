#include "paraload/study/case_row_codec.hpp"

#include <cstdint>
#include <cstring>
#include <string>

namespace paraload::study {

namespace {

template <class T>
void put(std::vector<std::byte>& bytes, const T& value) {
    const auto at = bytes.size();
    bytes.resize(at + sizeof(T));
    std::memcpy(bytes.data() + at, &value, sizeof(T));
}

class Reader {
  public:
    explicit Reader(std::span<const std::byte> bytes) : bytes_(bytes) {}
    bool done() const { return at_ == bytes_.size(); }
    std::size_t left() const { return bytes_.size() - at_; }
    template <class T>
    T get() {
        T value;
        std::memcpy(&value, take(sizeof(T)), sizeof(T));
        return value;
    }
    const std::byte* take(std::size_t n) {
        if (n > left()) truncated();
        const std::byte* p = bytes_.data() + at_;
        at_ += n;
        return p;
    }

    [[noreturn]] void truncated() const {
        throw CaseRowCodecError("case rows: the bytes end inside a row (" +
                                std::to_string(bytes_.size()) + " bytes)");
    }

  private:
    std::span<const std::byte> bytes_;
    std::size_t at_ = 0;
};

void put_doubles(std::vector<std::byte>& bytes, const std::vector<double>& v) {
    put(bytes, static_cast<std::uint64_t>(v.size()));
    for (double x : v) put(bytes, x);  // memcpy: the 64 bits as they are
}

std::vector<double> get_doubles(Reader& in) {
    const auto n = in.get<std::uint64_t>();
    // Checked against what is left before allocating (and before the
    // product, which a corrupt count would overflow).
    if (n > in.left() / sizeof(double)) in.truncated();
    const std::byte* p = in.take(n * sizeof(double));
    std::vector<double> v(n);
    // An empty vector's data() may be null, which memcpy may not be given
    // even for no bytes (UBSan's nonnull-attribute).
    if (n > 0) std::memcpy(v.data(), p, n * sizeof(double));
    return v;
}

}  // namespace

void encode_row(const CaseRow& row, std::vector<std::byte>& bytes) {
    put(bytes, row.case_index);
    put(bytes, static_cast<std::uint8_t>(row.status));
    put(bytes, static_cast<std::uint64_t>(row.message.size()));
    const auto at = bytes.size();
    bytes.resize(at + row.message.size());
    std::memcpy(bytes.data() + at, row.message.data(), row.message.size());
    put_doubles(bytes, row.inputs);
    put_doubles(bytes, row.outputs);
}

std::vector<CaseRow> decode_rows(std::span<const std::byte> bytes) {
    std::vector<CaseRow> rows;
    Reader in(bytes);
    while (!in.done()) {
        CaseRow row;
        row.case_index = in.get<std::uint64_t>();
        const auto status = in.get<std::uint8_t>();
        if (status > static_cast<std::uint8_t>(CaseStatus::numerical_failure))
            throw CaseRowCodecError("case rows: case " + std::to_string(row.case_index) +
                                    " has an unknown status code " + std::to_string(status));
        row.status = static_cast<CaseStatus>(status);
        const auto length = in.get<std::uint64_t>();
        const std::byte* text = in.take(length);
        row.message.assign(reinterpret_cast<const char*>(text), length);
        row.inputs = get_doubles(in);
        row.outputs = get_doubles(in);
        rows.push_back(std::move(row));
    }
    return rows;
}

}  // namespace paraload::study
