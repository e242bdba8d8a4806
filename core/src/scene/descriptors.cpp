#include "saltbed/scene/descriptors.hpp"

namespace saltbed {

const std::vector<Descriptor<BedModel>>& bed_model_descriptors() {
  static const std::vector<Descriptor<BedModel>> rows = [] {
    std::vector<Descriptor<BedModel>> table;
    for (int k = 0; k < kBedModelCount; ++k) {
      const BedModel model = all_bed_models()[k];
      table.push_back({model, bed_model_name(model), bed_model_citation(model), {}});
    }
    return table;
  }();
  return rows;
}

const std::vector<Descriptor<HopOutcome>>& hop_outcome_descriptors() {
  struct Text {
    HopOutcome value;
    std::string_view label;
    std::string_view doc;
  };
  static constexpr std::array<Text, kHopOutcomeCount> kTexts{{
      {HopOutcome::Impact, "impact", "the hop ended in an impact: an ordinary hop"},
      {HopOutcome::Rest, "at rest", "the grain came to rest (SaltationLimits)"},
      {HopOutcome::Suspended, "suspended", "the flight lasted longer than "
                                           "numerics.max_hop_duration"},
      {HopOutcome::StepLimit, "step limit", "the flight needed more than "
                                            "numerics.max_steps_per_hop steps"},
      {HopOutcome::Invalid, "invalid", "the state stopped being finite or left the model's "
                                       "range"},
  }};
  static const std::vector<Descriptor<HopOutcome>> rows = [] {
    std::vector<Descriptor<HopOutcome>> table;
    for (const Text& text : kTexts) {
      table.push_back({text.value, hop_outcome_name(text.value), text.label, text.doc});
    }
    return table;
  }();
  return rows;
}

bool is_adaptive(IntegratorKind kind) {
  const IntegratorDescriptor* row = find_descriptor(kIntegratorDescriptors, kind);
  return row != nullptr && row->adaptive;
}

std::vector<IntegratorKind> integrators_fixed_step_first() {
  std::vector<IntegratorKind> kinds;
  for (bool adaptive : {false, true}) {
    for (const IntegratorDescriptor& row : kIntegratorDescriptors) {
      if (row.adaptive == adaptive) kinds.push_back(row.value);
    }
  }
  return kinds;
}

const EffectDescriptor* find_effect(std::string_view name) {
  for (const EffectDescriptor& effect : kEffectDescriptors) {
    if (effect.name == name) return &effect;
  }
  return nullptr;
}

}  // namespace saltbed
