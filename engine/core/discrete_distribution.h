// Sampling an index in proportion to non-negative weights (cumulative table, binary search).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

namespace ls {

class DiscreteDistribution {
public:
    DiscreteDistribution() = default;
    explicit DiscreteDistribution(std::span<const double> weights) {
        cdf_.resize(weights.size());
        double sum = 0;
        for (size_t i = 0; i < weights.size(); ++i) {
            sum += std::max(0.0, weights[i]);
            cdf_[i] = sum;
        }
        total_ = sum;
    }

    bool empty() const { return total_ <= 0; }
    size_t size() const { return cdf_.size(); }
    double total() const { return total_; }
    double probability(size_t i) const {
        return ((cdf_[i] - (i > 0 ? cdf_[i - 1] : 0.0)) / total_);
    }

    // Index for u in [0, 1); never returns an index of zero weight.
    size_t sample(float u) const {
        const double target = static_cast<double>(u) * total_;
        const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), target);
        size_t i = std::min<size_t>(static_cast<size_t>(it - cdf_.begin()), cdf_.size() - 1);
        while (i > 0 && probability(i) <= 0) {
            --i;
        }
        return i;
    }
    // The same index, and where u fell inside its share of [0, 1), rescaled to [0, 1): a fresh
    // uniform number for a second choice (with the bits of u that the first choice left).
    size_t sample(float u, float& remainder) const {
        const size_t i = sample(u);
        const double below = i > 0 ? cdf_[i - 1] : 0.0, width = cdf_[i] - below;
        remainder = static_cast<float>(
            std::clamp((static_cast<double>(u) * total_ - below) / width, 0.0, 0.99999994));
        return i;
    }

private:
    std::vector<double> cdf_;
    double total_ = 0;
};

} // namespace ls
