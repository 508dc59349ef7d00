#include "formats/genome_json.hpp"

#include <array>
#include <string_view>
#include <utility>

namespace dancevo::formats {

namespace {

constexpr std::array<std::pair<neat::NodeKind, std::string_view>, 4> kKindNames{{
    {neat::NodeKind::input, "input"},
    {neat::NodeKind::bias, "bias"},
    {neat::NodeKind::hidden, "hidden"},
    {neat::NodeKind::output, "output"},
}};

}  // namespace

std::string_view node_kind_name(neat::NodeKind kind) {
  for (const auto& [k, name] : kKindNames) {
    if (k == kind) return name;
  }
  return "hidden";
}

std::optional<neat::NodeKind> node_kind_from_name(std::string_view name) {
  for (const auto& [kind, known] : kKindNames) {
    if (known == name) return kind;
  }
  return std::nullopt;
}

neat::NodeKind node_kind_from(const JsonReader& reader) {
  const std::string text = reader.string();
  if (const auto kind = node_kind_from_name(text)) return *kind;
  reader.fail("unknown node kind \"" + text + "\" (input, bias, hidden or output)");
}

nlohmann::ordered_json genome_to_json(const neat::Genome& genome) {
  nlohmann::ordered_json nodes = nlohmann::ordered_json::array();
  for (const auto& node : genome.nodes) {
    nodes.push_back({{"id", node.id}, {"kind", node_kind_name(node.kind)}});
  }
  nlohmann::ordered_json connections = nlohmann::ordered_json::array();
  for (const auto& c : genome.connections) {
    connections.push_back({{"innovation", c.innovation},
                           {"source", c.source},
                           {"target", c.target},
                           {"weight", c.weight},
                           {"enabled", c.enabled}});
  }
  return {{"nodes", std::move(nodes)}, {"connections", std::move(connections)}};
}

neat::Genome genome_from_json(const JsonReader& reader) {
  neat::Genome genome;
  const JsonReader nodes = reader.field("nodes");
  genome.nodes.reserve(nodes.array_size());
  for (std::size_t i = 0; i < nodes.array_size(); ++i) {
    const JsonReader node = nodes.element(i);
    genome.nodes.push_back(
        {static_cast<neat::NodeId>(node.field("id").unsigned_integer(kMaxNodeId)),
         node_kind_from(node.field("kind"))});
  }
  const JsonReader connections = reader.field("connections");
  genome.connections.reserve(connections.array_size());
  for (std::size_t i = 0; i < connections.array_size(); ++i) {
    const JsonReader c = connections.element(i);
    genome.connections.push_back(
        {c.field("innovation").unsigned_integer(),
         static_cast<neat::NodeId>(c.field("source").unsigned_integer(kMaxNodeId)),
         static_cast<neat::NodeId>(c.field("target").unsigned_integer(kMaxNodeId)),
         c.field("weight").finite_number(), c.field("enabled").boolean()});
  }
  neat::sort_genes(genome);
  if (const auto problem = neat::find_genome_problem(genome)) reader.fail(*problem);
  return genome;
}

}  // namespace dancevo::formats
