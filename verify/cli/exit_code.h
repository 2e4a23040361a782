#pragma once
/// @file
/// The error contract of the command line, in one place: every exception that can leave the
/// library maps to an exit status and one stderr line (verify/cli/error_line.h).
///
/// | exit | what | exceptions |
/// |---|---|---|
/// | 2 | bad input | dynlift::InputError |
/// | 3 | an external tool or the file system failed | dynlift::ToolError, std::filesystem::filesystem_error, std::bad_alloc ("out of memory") |
/// | any | another MPI rank's failure | dynlift::DistributedFailure: that rank's status and line |
/// | 4 | a numerical method failed on validated input | dynlift::NumericalError, SimTK::Exception::Base, any other std::exception, anything else |
///
/// Exit 0 (success) and 1 (a verification identity failed) are results, not exceptions.

#include <exception>
#include <filesystem>
#include <new>
#include <stdexcept>
#include <string>

#include <SimTKcommon/internal/Exception.h>

#include "model/input_error.h"
#include "verify/cli/error_line.h"
#include "verify/distribute/work_distribution.h"
#include "verify/io/tool_error.h"

namespace dynlift {

/// Exit status of bad input.
constexpr int kExitBadInput = 2;
/// Exit status of a failed external tool, the file system or memory.
constexpr int kExitToolOrSystem = 3;
/// Exit status of a numerical failure (or any exception the library did not classify).
constexpr int kExitNumerical = 4;

/// The exit status for an exception and its stderr line (errorLine(): one line, newline
/// included).
/// @param error a non-null exception pointer (from std::current_exception()).
/// @param line receives the line to print on stderr.
/// @return the exit status: 2, 3 or 4.
inline int exitCodeFor(std::exception_ptr error, std::string& line) {
  try {
    std::rethrow_exception(error);
  } catch (const DistributedFailure& e) {
    // Another rank's failure (or this one's, seen by every rank): classified where it happened.
    line = e.line();
    return e.exitCode();
  } catch (const InputError& e) {
    line = errorLine(e.what());
    return kExitBadInput;
  } catch (const NumericalError& e) {
    line = errorLine(std::string("numerical failure: ") + e.what());
    return kExitNumerical;
  } catch (const ToolError& e) {
    line = errorLine(e.what());
    return kExitToolOrSystem;
  } catch (const std::filesystem::filesystem_error& e) {
    line = errorLine(e.what());
    return kExitToolOrSystem;
  } catch (const std::bad_alloc&) {
    line = errorLine("out of memory");
    return kExitToolOrSystem;
  } catch (const SimTK::Exception::Base& e) {
    // Simbody's messages run over several lines (file, line, method); errorLine() joins them.
    line = errorLine(std::string("numerical failure: Simbody: ") + e.getMessage());
    return kExitNumerical;
  } catch (const std::exception& e) {
    // std::runtime_error, std::logic_error, std::domain_error, std::invalid_argument, ...: a
    // solver's precondition or a failure the library did not classify.
    line = errorLine(std::string("numerical failure: ") + e.what());
    return kExitNumerical;
  } catch (...) {
    line = errorLine("numerical failure: an exception of unknown type");
    return kExitNumerical;
  }
}

}  // namespace dynlift
