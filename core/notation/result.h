#pragma once
// Errors as values: every fallible core function returns Result<T>.

#include <string>
#include <utility>
#include <variant>

namespace hc {

/// A user-facing error with an optional 1-based position (0 = unknown).
struct Error {
    std::string message;
    int line = 0;
    int column = 0;

    /// "line 3, column 7: unexpected '9'" (position parts omitted when unknown).
    std::string describe() const {
        std::string out;
        if (line > 0)
            out += "line " + std::to_string(line);
        if (column > 0)
            out += (out.empty() ? "" : ", ") + std::string("column ") + std::to_string(column);
        if (!out.empty())
            out += ": ";
        return out + message;
    }
};

template <class T> class [[nodiscard]] Result {
public:
    Result(T value) : m_v(std::move(value)) {}
    Result(Error error) : m_v(std::move(error)) {}

    bool ok() const { return m_v.index() == 0; }
    explicit operator bool() const { return ok(); }
    const T& value() const& { return std::get<0>(m_v); }
    T& value() & { return std::get<0>(m_v); }
    T&& value() && { return std::get<0>(std::move(m_v)); }
    const T& operator*() const& { return value(); }
    const T* operator->() const { return &value(); }
    const Error& error() const { return std::get<1>(m_v); }

private:
    std::variant<T, Error> m_v;
};

/// Result of an operation that yields nothing but may fail.
struct Ok {};
using Status = Result<Ok>;

} // namespace hc
