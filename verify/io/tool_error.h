#pragma once
/// @file
/// The error of an external tool (gnuplot) or of the file system: exit status 3, neither a
/// verification failure (1) nor bad input (2). Its message is one line.

#include <cstring>
#include <stdexcept>
#include <string>

namespace dynlift {

/// An external tool failed or is missing, or the file system refused (a full disk, a
/// file-size limit, a read-only folder). what() is one line, the tool's or the system's own
/// reason included.
class ToolError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A ToolError for a failed system call on `path`: "<what> <path>: <strerror(err)>".
/// @param what what was being done ("cannot write").
/// @param path the file or folder.
/// @param err the errno of the failed call.
/// @return the error, to throw.
inline ToolError fileError(const std::string& what, const std::string& path, int err) {
  return ToolError(what + " " + path + ": " + std::strerror(err));
}

}  // namespace dynlift
