#pragma once
// Typed errors of Kinema. Every reader/writer error derives from kinema::Error.

#include <cstddef>
#include <stdexcept>
#include <string>

#include "core/Escape.h"
#include "core/Translate.h"

namespace kinema {

/// Base of all Kinema errors.
class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A parse error in a text file: what() reads "file:line:column: message". Bytes of the file quoted in
/// the message that would not print (a binary file's) are escaped, "\xA5" (core::printableBytes).
class ParseError : public Error {
public:
    ParseError(std::string file, std::size_t line, std::size_t column, const std::string& message)
        : Error(core::printableBytes(file) + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
                core::printableBytes(message)),
          m_file(std::move(file)),
          m_line(line),
          m_column(column),
          m_message(core::printableBytes(message)) {}
    const std::string& file() const { return m_file; }
    std::size_t line() const { return m_line; }      ///< 1-based
    std::size_t column() const { return m_column; }  ///< 1-based, in bytes
    const std::string& message() const { return m_message; }  ///< without the location prefix

private:
    std::string m_file;
    std::size_t m_line;
    std::size_t m_column;
    std::string m_message;
};

/// An operation was cancelled by the user (progress callback returned false).
class CancelledError : public Error {
public:
    CancelledError() : Error(core::translate("kinema::core::Error", "cancelled")) {}
};

/// Writing or reading a file failed at the OS level (open, write, rename).
class IoError : public Error {
public:
    using Error::Error;
};

}  // namespace kinema
