#include "saltbed/descriptors.hpp"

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

const EffectDescriptor* find_effect(std::string_view name) {
  for (const EffectDescriptor& effect : kEffectDescriptors) {
    if (effect.name == name) return &effect;
  }
  return nullptr;
}

}  // namespace saltbed
