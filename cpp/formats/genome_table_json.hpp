#pragma once
// A genome as two compact tables, the form population files (version 2 on)
// use, since they hold hundreds of genomes (FILE_FORMATS.md):
//   {"nodes": {"columns": ["id", "kind"], "rows": [[0, "input"], ...]},
//    "connections": {"columns": ["source", "target", "weight", "enabled", "innovation"],
//                    "rows": [[0, 17, 0.25, true, 0], ...]}}
// Plain JSON any tool can read. The writer puts one row per line, starting at
// column 0 (indenting thousands of rows as deep as they sit would make a third
// of the file spaces), and writes weights in the shortest form that reads back
// to the same double (std::to_chars), so a round trip is bit-exact.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "common/json_reader.hpp"
#include "neat/genome.hpp"

namespace dancevo::formats {

inline constexpr std::array<std::string_view, 2> kNodeColumns{"id", "kind"};
inline constexpr std::array<std::string_view, 5> kConnectionColumns{"source", "target", "weight",
                                                                    "enabled", "innovation"};

// Appends the genome's JSON object as it sits at column `indent` of a
// document (see json_writer.hpp); written straight to text because a
// population file holds tens of thousands of rows.
void append_genome_tables(const neat::Genome& genome, std::size_t indent, std::string& out);

// Reads and checks a genome in table form: the column lists must be exactly
// the ones above, every row must have one value per column, rows may come in
// any order. Problems that belong to one row (a wrong value, a connection to a
// node the genome lacks, an innovation used twice) name the row, e.g.
// "genome.connections.rows[17]: has 4 values, expected 5"; the remaining rules
// of find_genome_problem name the genome. Throws InputError.
neat::Genome genome_from_tables(const JsonReader& reader);

}  // namespace dancevo::formats
