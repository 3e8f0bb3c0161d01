#pragma once
// Numbers of many items stored column by column (structure of arrays): column c of item k is
// data()[c * stride() + k]. Loops that read and write each column at index k only are what the
// compiler vectorises (physics/contact_batch.hpp, physics/bridge_batch.hpp). Each item also
// carries a 32-bit tag (e.g. the list pair it belongs to). The storage grows to the largest
// capacity asked for and is then reused: no allocation once a run has settled.
#include "core/lanes.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wetdem {

template <std::size_t NumColumns>
class ColumnStore {
public:
    /// Empties the store and makes room for `capacity` items.
    void clear(std::size_t capacity)
    {
        tag.clear();
        if (capacity > stride_) {
            stride_ = capacity;
            data_.assign(NumColumns * stride_, 0.0);
        }
    }
    [[nodiscard]] std::size_t size() const noexcept { return tag.size(); }

    /// Index of a new item with tag t, its columns unset. \pre size() < the capacity given to clear()
    std::size_t push(std::uint32_t t)
    {
        tag.push_back(t);
        return tag.size() - 1;
    }

    [[nodiscard]] double& at(std::size_t column, std::size_t k) noexcept { return data_[column * stride_ + k]; }
    [[nodiscard]] double at(std::size_t column, std::size_t k) const noexcept { return data_[column * stride_ + k]; }
    /// Columns column, column + 1, column + 2 of item k as a 3-vector.
    [[nodiscard]] Lane3<double> get(std::size_t column, std::size_t k) const noexcept
    {
        return {at(column, k), at(column + 1, k), at(column + 2, k)};
    }
    void put(std::size_t column, std::size_t k, const Lane3<double>& v) noexcept
    {
        at(column, k) = v.x;
        at(column + 1, k) = v.y;
        at(column + 2, k) = v.z;
    }
    [[nodiscard]] double* data() noexcept { return data_.data(); }
    [[nodiscard]] std::size_t stride() const noexcept { return stride_; }

    std::vector<std::uint32_t> tag;  ///< one per item

private:
    std::vector<double> data_;
    std::size_t stride_ = 0;
};

/// Column access inside a vectorised loop: raw pointer and stride, no bounds, no aliasing checks.
struct ColumnView {
    double* col;
    std::size_t stride;
    [[nodiscard]] double& operator()(std::size_t c, std::size_t k) const noexcept { return col[c * stride + k]; }
    [[nodiscard]] Lane3<double> get(std::size_t c, std::size_t k) const noexcept
    {
        return {col[c * stride + k], col[(c + 1) * stride + k], col[(c + 2) * stride + k]};
    }
    void put(std::size_t c, std::size_t k, const Lane3<double>& v) const noexcept
    {
        col[c * stride + k] = v.x;
        col[(c + 1) * stride + k] = v.y;
        col[(c + 2) * stride + k] = v.z;
    }
};

template <std::size_t N>
[[nodiscard]] inline ColumnView view(ColumnStore<N>& s) noexcept { return {s.data(), s.stride()}; }

}  // namespace wetdem
