// Numbers of untrusted JSON as C++ integers. nlohmann's get<int>() casts a float value (1e300) to int, which is
// undefined behaviour when it is out of range, and truncates 1.5 silently; JsonInteger checks instead.
// Header-only: the modules that read JSON link nlohmann_json themselves (core does not).
#pragma once

#include <cmath>
#include <concepts>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace gcasp {

// The error of a JSON field: a nlohmann::json::exception, so that every reader's existing handler of malformed
// JSON (which names the file) handles it too.
class JsonFieldError : public nlohmann::json::exception {
 public:
  explicit JsonFieldError(const std::string& what) : nlohmann::json::exception(0, what.c_str()) {}
};

// `value` as T: an integer number, or a float with an integral value, within T's range. Throws JsonFieldError
// "<what> = <value> is not an integer in [<min>, <max>]" otherwise.
template <std::integral T>
T JsonInteger(const nlohmann::json& value, const std::string& what, T min = std::numeric_limits<T>::min(),
              T max = std::numeric_limits<T>::max()) {
  auto fail = [&]() -> T {
    throw JsonFieldError(what + " = " + value.dump() + " is not an integer in [" + std::to_string(min) + ", " +
                         std::to_string(max) + "]");
  };
  if (value.is_number_unsigned()) {
    const auto v = value.get<nlohmann::json::number_unsigned_t>();
    return std::cmp_less(v, min) || std::cmp_greater(v, max) ? fail() : static_cast<T>(v);
  }
  if (value.is_number_integer()) {
    const auto v = value.get<nlohmann::json::number_integer_t>();
    return std::cmp_less(v, min) || std::cmp_greater(v, max) ? fail() : static_cast<T>(v);
  }
  if (value.is_number_float()) {
    const double v = value.get<double>();
    // min and max + 1 are exact as doubles, or (64-bit max) round up to 2^63 or 2^64: the range test is exact.
    if (!std::isfinite(v) || v != std::trunc(v) || v < static_cast<double>(min) ||
        v >= static_cast<double>(max) + 1.0) {
      return fail();
    }
    return static_cast<T>(v);
  }
  if (value.is_number()) return fail();
  throw JsonFieldError(what + " is " + std::string(value.type_name()) + ", not a number");
}

// JsonInteger of object[key]; throws JsonFieldError naming the key when it is missing.
template <std::integral T>
T JsonInteger(const nlohmann::json& object, const char* key, const std::string& where,
              T min = std::numeric_limits<T>::min(), T max = std::numeric_limits<T>::max()) {
  const std::string what = where.empty() ? std::string(key) : where + "." + key;
  if (!object.is_object() || !object.contains(key)) throw JsonFieldError(what + " is missing");
  return JsonInteger<T>(object[key], what, min, max);
}

}  // namespace gcasp
