#include "optim/gain_layout.hpp"

namespace sptune {

GainLayout::GainLayout(const DesignSpec& spec) : base_(spec.params) {
  for (const auto& [param, range] : spec.search) {
    entries_.push_back({param, genes_.size(), range.per_axis});
    const ga::Gene gene{range.lower, range.upper, range.log ? ga::GeneKind::log : ga::GeneKind::real};
    const int count = range.per_axis ? 6 : 1;
    for (int i = 0; i < count; ++i) {
      genes_.push_back(gene);
      names_.push_back(range.per_axis ? param + "[" + std::to_string(i) + "]" : param);
    }
  }
}

nlohmann::json GainLayout::parameters(std::span<const double> x) const {
  nlohmann::json p = base_;
  for (const Entry& e : entries_) {
    if (e.per_axis) {
      p[e.param] = std::vector<double>(x.begin() + static_cast<std::ptrdiff_t>(e.first),
                                       x.begin() + static_cast<std::ptrdiff_t>(e.first + 6));
    } else {
      p[e.param] = x[e.first];
    }
  }
  return p;
}

std::vector<double> GainLayout::values(std::span<const double> x, const std::string& param) const {
  for (const Entry& e : entries_)
    if (e.param == param) {
      const std::size_t n = e.per_axis ? 6 : 1;
      return {x.begin() + static_cast<std::ptrdiff_t>(e.first), x.begin() + static_cast<std::ptrdiff_t>(e.first + n)};
    }
  return {};
}

std::vector<double> GainLayout::from_base() const {
  std::vector<double> x(genes_.size());
  for (const Entry& e : entries_) {
    const auto it = base_.find(e.param);
    if (it == base_.end()) return {};
    for (std::size_t i = 0; i < (e.per_axis ? 6u : 1u); ++i) {
      double v = 0.0;
      if (it->is_number()) {
        v = it->get<double>();
      } else if (it->is_array() && it->size() == 6 && (*it)[e.per_axis ? i : 0].is_number()) {
        if (!e.per_axis) {  // a shared gene can only start from equal values
          for (const auto& y : *it)
            if (y != (*it)[0]) return {};
        }
        v = (*it)[e.per_axis ? i : 0].get<double>();
      } else {
        return {};
      }
      const ga::Gene& g = genes_[e.first + i];
      if (!(v >= g.lower && v <= g.upper)) return {};
      x[e.first + i] = v;
    }
  }
  return x;
}

}  // namespace sptune
