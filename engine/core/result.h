#pragma once
// Result<T>: a value or an Error, returned by everything that reads user input.
// Bugs are asserts; bad input is an Error whose message names the file, line and problem.

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace tdbn {

// A user-facing failure. `message` is complete: "path:line: what was wrong".
struct Error {
    std::string message;
};

// Holds either a T or an Error. Access the value only after checking ok().
template <class T>
class [[nodiscard]] Result {
  public:
    Result(T value) : state_(std::move(value)) {}
    Result(Error error) : state_(std::move(error)) {}

    bool ok() const { return state_.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & {
        assert(ok());
        return std::get<0>(state_);
    }
    const T& value() const& {
        assert(ok());
        return std::get<0>(state_);
    }
    T&& value() && {
        assert(ok());
        return std::get<0>(std::move(state_));
    }
    const Error& error() const {
        assert(!ok());
        return std::get<1>(state_);
    }

  private:
    std::variant<T, Error> state_;
};

// Result for operations that produce nothing but may fail.
struct Ok {};
using Status = Result<Ok>;

}  // namespace tdbn
