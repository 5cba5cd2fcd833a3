#pragma once
/// The names of the quantization modes and objectives, as the CLI options, the JSON reports
/// and the Python bindings spell them ("fixed", "flexible", "padded"; "arc", "feature"), read
/// both ways. Mode names come from quant::modeName (critical_entities.hpp), so there is one
/// table per enum.

#include <optional>
#include <string_view>

#include "flexhex/quant/critical_entities.hpp"
#include "flexhex/quant/quantize.hpp"

namespace flexhex::quant {

/// The mode whose modeName is `name`, or nothing if no mode has that name.
[[nodiscard]] std::optional<SingularityMode> parseSingularityMode(std::string_view name);

/// "arc" or "feature".
[[nodiscard]] const char* objectiveKindName(ObjectiveKind kind);
/// The objective named `name`, or nothing if no objective has that name.
[[nodiscard]] std::optional<ObjectiveKind> parseObjectiveKind(std::string_view name);

}  // namespace flexhex::quant
