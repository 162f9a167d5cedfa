// Errors thrown by the library. Every message is one line that names the problem,
// so the CLI can print it as is and exit non-zero.
#pragma once
#include <stdexcept>
#include <string>
#include <utility>

#include "huygens/export.hpp"

namespace huygens {

// Base of every error the library throws on purpose.
class HUYGENS_API Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bad user input: a missing or malformed scene file, an absurd option value.
class HUYGENS_API InputError : public Error {
public:
    using Error::Error;
};

// An option value out of range. what() names the option by its field, e.g.
// "RenderOptions::samplesPerPixel 0 must be at least 1"; field() ("samplesPerPixel",
// "resampling.radius") and problem() ("0 must be at least 1") let a front end name the
// option its own way (the CLI names its flag).
class HUYGENS_API OptionError : public InputError {
public:
    OptionError(const std::string& options, std::string field, std::string problem)
        : InputError(options + "::" + field + " " + problem), field_(std::move(field)), problem_(std::move(problem)) {}
    const std::string& field() const { return field_; }
    const std::string& problem() const { return problem_; }

private:
    std::string field_, problem_;
};

// The Vulkan device is missing, lacks a feature, runs out of memory, or a call failed.
class HUYGENS_API DeviceError : public Error {
public:
    using Error::Error;
};

// Writing an output file failed.
class HUYGENS_API OutputError : public Error {
public:
    using Error::Error;
};

}  // namespace huygens
