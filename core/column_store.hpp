#pragma once
// Numbers of many items stored column by column (structure of arrays): column c of item k is
// view()(c, k). Loops that read and write each column at index k only are what the
// compiler vectorises (physics/contact_batch.hpp, physics/bridge_batch.hpp). Each item also
// carries a 32-bit tag (e.g. the list pair it belongs to). The storage grows to the largest
// capacity asked for and is then reused: no allocation once a run has settled.
#include "core/lanes.hpp"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace wetdem {

/// Column access inside a vectorised loop: raw pointer and stride, no bounds, no aliasing checks.
struct ColumnView {
    double* col;
    std::size_t stride;
    [[nodiscard]] double& operator()(std::size_t c, std::size_t k) const noexcept { return col[c * stride + k]; }
    /// Columns c, c + 1, c + 2 of item k as a 3-vector.
    [[nodiscard]] Lane3<double> get(std::size_t c, std::size_t k) const noexcept
    {
        return {(*this)(c, k), (*this)(c + 1, k), (*this)(c + 2, k)};
    }
    void put(std::size_t c, std::size_t k, const Lane3<double>& v) const noexcept
    {
        (*this)(c, k) = v.x;
        (*this)(c + 1, k) = v.y;
        (*this)(c + 2, k) = v.z;
    }
};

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

    /// Column c of item k is view()(c, k) (the form the vectorised loops use).
    [[nodiscard]] ColumnView view() noexcept { return {data_.data(), stride_}; }
    [[nodiscard]] double& at(std::size_t column, std::size_t k) noexcept { return view()(column, k); }
    [[nodiscard]] double at(std::size_t column, std::size_t k) const noexcept { return data_[column * stride_ + k]; }
    /// Columns column, column + 1, column + 2 of item k as a 3-vector.
    [[nodiscard]] Lane3<double> get(std::size_t column, std::size_t k) const noexcept
    {
        return {at(column, k), at(column + 1, k), at(column + 2, k)};
    }
    void put(std::size_t column, std::size_t k, const Lane3<double>& v) noexcept { view().put(column, k, v); }

    std::vector<std::uint32_t> tag;  ///< one per item

private:
    std::vector<double> data_;
    std::size_t stride_ = 0;
};

}  // namespace wetdem
