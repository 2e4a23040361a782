#pragma once
/// @file
/// The report's glossary: one entry per symbol, in the report's notation and the paper's, with
/// its meaning, unit and scenario or JSON key, and the symbol scanner the report uses to list
/// every subscripted symbol its text emits (so that a test can hold the two together).

#include <set>
#include <string>
#include <vector>

namespace dynlift {

/// One symbol of the report.
struct GlossaryEntry {
  /// The symbol in the report's markup (`_{..}` subscript), e.g. "ω_{all}".
  std::string symbol;
  /// Further spellings the report uses for the same quantity (e.g. "τ_{edg2}" beside "τ_{edg1}").
  std::vector<std::string> aliases;
  std::string paper;    ///< how the paper writes it, with its inconsistencies named
  std::string meaning;  ///< what it is, in words
  std::string unit;     ///< SI unit, "1" when dimensionless
  std::string key;      ///< scenario key or JSON key of `dynlift design|verify --json`, or "" when none
};

/// @return every symbol of the report, in reading order (inputs, the design, impact, motion,
///         constraints).
const std::vector<GlossaryEntry>& glossary();

/// The subscripted symbols of a text in the report's markup: each `X_{sub}` where X is the run
/// of Latin or Greek letters right before the underscore, written back as "X_{sub}".
/// @param markup text in the report's markup.
/// @return the symbols, e.g. {"m_{all}", "r_{AB}"} for "m_{all} |r_{AB}|".
std::set<std::string> collectSymbols(const std::string& markup);

/// @return every spelling the glossary defines (each entry's symbol and aliases).
std::set<std::string> glossarySymbols();

}  // namespace dynlift
