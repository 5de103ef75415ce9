#pragma once
#include <stdexcept>
#include <string>

namespace jamscope {

/// A problem with what the user gave: a parameter out of range, an inconsistent or corrupt file.
/// The message names the parameter or the file and says what is valid.
class BadInput : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A failure of the system: a file that cannot be written, a full disk.
class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// The caller asked a long computation to stop.
class Cancelled : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace jamscope
