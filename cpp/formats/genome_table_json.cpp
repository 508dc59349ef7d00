#include "formats/genome_table_json.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "formats/genome_json.hpp"
#include "formats/json_writer.hpp"

namespace dancevo::formats {

namespace {

template <std::size_t N>
nlohmann::ordered_json column_list(const std::array<std::string_view, N>& columns) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto name : columns) list.push_back(name);
  return list;
}

// One value of a row. Integers and doubles through std::to_chars: exact, and
// the shortest text that reads back to the same double.
template <typename Number>
void append_number(Number value, std::string& out) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, value).ptr;
  out.append(text, end);
}

void append_weight(double weight, std::string& out) {
  const std::size_t start = out.size();
  append_number(weight, out);
  // "1" would read back as an integer; "1.0" says it is a weight.
  if (out.find_first_of(".e", start) == std::string::npos) out.append(".0");
}

template <std::size_t N, typename RowWriter>
void append_table(std::string_view name, const std::array<std::string_view, N>& columns,
                  std::size_t row_count, const RowWriter& append_row, std::size_t indent,
                  bool& first, std::string& out) {
  begin_item(first, indent, out);
  append_key(name, out);
  out.push_back('{');
  bool first_member = true;
  begin_item(first_member, indent + 2, out);
  append_key("columns", out);
  out.append(column_list(columns).dump());
  begin_item(first_member, indent + 2, out);
  append_key("rows", out);
  out.push_back('[');
  for (std::size_t i = 0; i < row_count; ++i) {
    out.append(i == 0 ? "\n" : ",\n");
    append_row(i);
  }
  if (row_count > 0) {
    out.push_back('\n');
    out.append(indent + 2, ' ');
  }
  out.push_back(']');
  out.push_back('\n');
  out.append(indent, ' ');
  out.push_back('}');
}

// {"columns": [...], "rows": [...]}: the column list must be exactly the
// expected one (a reader that guessed columns could swap source and target
// without noticing). Returns the rows.
template <std::size_t N>
JsonReader table_rows(const JsonReader& table, const std::array<std::string_view, N>& columns) {
  const JsonReader listed = table.field("columns");
  const nlohmann::json& names = listed.json();
  bool expected = names.is_array() && names.size() == N;
  for (std::size_t i = 0; expected && i < N; ++i) {
    expected = names[i].is_string() && names[i].get_ref<const std::string&>() == columns[i];
  }
  if (!expected) {
    listed.fail("must be " + column_list(columns).dump() + ", not " + names.dump());
  }
  JsonReader rows = table.field("rows");
  rows.array_size();  // fails unless it is an array
  return rows;
}

// One row of a table. Values are checked directly on the parsed JSON and the
// place (a path string) is only spelled out when something is wrong: a
// population holds tens of thousands of rows.
template <std::size_t N>
class Row {
 public:
  Row(const JsonReader& rows, std::size_t index, const std::array<std::string_view, N>& columns)
      : rows_(rows), index_(index), columns_(columns), values_(rows.json()[index]) {
    if (!values_.is_array() || values_.size() != N) {
      const std::size_t size = place().array_size();
      place().fail("has " + std::to_string(size) + " values, expected " + std::to_string(N));
    }
  }

  std::uint64_t unsigned_integer(std::size_t column, std::uint64_t max) const {
    const nlohmann::json& value = values_[column];
    if (value.is_number_unsigned() && value.get<std::uint64_t>() <= max) {
      return value.get<std::uint64_t>();
    }
    return cell(column).unsigned_integer(max);
  }

  double finite_number(std::size_t column) const {
    const nlohmann::json& value = values_[column];
    if (value.is_number_float() && std::isfinite(value.get<double>())) return value.get<double>();
    return cell(column).finite_number();
  }

  bool boolean(std::size_t column) const {
    const nlohmann::json& value = values_[column];
    return value.is_boolean() ? value.get<bool>() : cell(column).boolean();
  }

  neat::NodeKind node_kind(std::size_t column) const {
    const nlohmann::json& value = values_[column];
    if (value.is_string()) {
      if (const auto kind = node_kind_from_name(value.get_ref<const std::string&>())) return *kind;
    }
    return node_kind_from(cell(column));
  }

  JsonReader place() const {
    return JsonReader(values_, rows_.file(), rows_.path() + "[" + std::to_string(index_) + "]");
  }

  // "...rows[17][2] (weight)": the column's name saves counting.
  JsonReader cell(std::size_t column) const {
    return JsonReader(values_[column], rows_.file(),
                      place().path() + "[" + std::to_string(column) + "] (" +
                          std::string(columns_[column]) + ")");
  }

 private:
  const JsonReader& rows_;
  std::size_t index_;
  const std::array<std::string_view, N>& columns_;
  const nlohmann::json& values_;
};

// Positions in kConnectionColumns.
enum ConnectionColumn : std::size_t { kSource, kTarget, kWeight, kEnabled, kInnovation };

}  // namespace

void append_genome_tables(const neat::Genome& genome, std::size_t indent, std::string& out) {
  out.push_back('{');
  bool first = true;
  append_table(
      "nodes", kNodeColumns, genome.nodes.size(),
      [&](std::size_t i) {
        const neat::NodeGene& node = genome.nodes[i];
        out.push_back('[');
        append_number(node.id, out);
        out.append(",\"");
        out.append(node_kind_name(node.kind));
        out.append("\"]");
      },
      indent + 2, first, out);
  append_table(
      "connections", kConnectionColumns, genome.connections.size(),
      [&](std::size_t i) {
        const neat::ConnectionGene& c = genome.connections[i];
        out.push_back('[');
        append_number(c.source, out);
        out.push_back(',');
        append_number(c.target, out);
        out.push_back(',');
        append_weight(c.weight, out);
        out.append(c.enabled ? ",true," : ",false,");
        append_number(c.innovation, out);
        out.push_back(']');
      },
      indent + 2, first, out);
  out.push_back('\n');
  out.append(indent, ' ');
  out.push_back('}');
}

neat::Genome genome_from_tables(const JsonReader& reader) {
  neat::Genome genome;
  const JsonReader node_rows = table_rows(reader.field("nodes"), kNodeColumns);
  genome.nodes.reserve(node_rows.json().size());
  for (std::size_t i = 0; i < node_rows.json().size(); ++i) {
    const Row row(node_rows, i, kNodeColumns);
    genome.nodes.push_back(
        {static_cast<neat::NodeId>(row.unsigned_integer(0, kMaxNodeId)), row.node_kind(1)});
  }
  std::stable_sort(genome.nodes.begin(), genome.nodes.end(),
                   [](const neat::NodeGene& a, const neat::NodeGene& b) { return a.id < b.id; });

  // Each gene keeps its row number until the rows are sorted, so that a
  // problem of one gene can name its row.
  struct NumberedGene {
    neat::ConnectionGene gene;
    std::size_t row;
  };
  const JsonReader connection_rows = table_rows(reader.field("connections"), kConnectionColumns);
  std::vector<NumberedGene> genes;
  genes.reserve(connection_rows.json().size());
  for (std::size_t i = 0; i < connection_rows.json().size(); ++i) {
    const Row row(connection_rows, i, kConnectionColumns);
    const neat::ConnectionGene gene{
        row.unsigned_integer(kInnovation, UINT64_MAX),
        static_cast<neat::NodeId>(row.unsigned_integer(kSource, kMaxNodeId)),
        static_cast<neat::NodeId>(row.unsigned_integer(kTarget, kMaxNodeId)),
        row.finite_number(kWeight), row.boolean(kEnabled)};
    for (const auto end : {kSource, kTarget}) {
      const neat::NodeId id = end == kSource ? gene.source : gene.target;
      if (!genome.has_node(id)) {
        row.place().fail(std::string(kConnectionColumns[end]) + " " + std::to_string(id) +
                         " is not a node of this genome (dangling connection)");
      }
    }
    genes.push_back({gene, i});
  }
  std::stable_sort(genes.begin(), genes.end(), [](const NumberedGene& a, const NumberedGene& b) {
    return a.gene.innovation < b.gene.innovation;
  });
  for (std::size_t k = 1; k < genes.size(); ++k) {
    if (genes[k].gene.innovation == genes[k - 1].gene.innovation) {
      Row(connection_rows, genes[k].row, kConnectionColumns)
          .place()
          .fail("duplicate innovation " + std::to_string(genes[k].gene.innovation) +
                " (also in rows[" + std::to_string(genes[k - 1].row) + "])");
    }
  }
  genome.connections.reserve(genes.size());
  for (const auto& numbered : genes) genome.connections.push_back(numbered.gene);
  if (const auto problem = neat::find_genome_problem(genome)) reader.fail(*problem);
  return genome;
}

}  // namespace dancevo::formats
