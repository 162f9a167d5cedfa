// Errors thrown by the library. Every message is one line that names the problem,
// so the CLI can print it as is and exit non-zero.
#pragma once
#include <stdexcept>
#include <string>

namespace huygens {

// Base of every error the library throws on purpose.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// Bad user input: a missing or malformed scene file, an absurd option value.
class InputError : public Error {
public:
    using Error::Error;
};

// The Vulkan device is missing, lacks a feature, runs out of memory, or a call failed.
class DeviceError : public Error {
public:
    using Error::Error;
};

// Writing an output file failed.
class OutputError : public Error {
public:
    using Error::Error;
};

}  // namespace huygens
