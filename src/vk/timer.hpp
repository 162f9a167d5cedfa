// Per-pass GPU times from timestamp queries, accumulated over submissions.
#pragma once
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "vk/handle.hpp"

namespace huygens::vk {

class Context;

struct PassTime {
    std::string pass;
    double milliseconds = 0.0;  // summed over every recorded instance
    std::uint32_t count = 0;    // how many instances were summed
};

class PassTimer {
public:
    static constexpr std::uint32_t kMaxScopes = 2048;  // per submission (PLT: two per tile)
    explicit PassTimer(Context& context);

    bool enabled() const { return bool(pool_); }
    void reset(VkCommandBuffer commands);  // at the start of a recording
    void begin(VkCommandBuffer commands, const std::string& pass);
    void end(VkCommandBuffer commands);
    // After the submission completed: adds this submission's times to the totals.
    void collect();
    const std::vector<PassTime>& totals() const { return totals_; }
    void clearTotals() { totals_.clear(); }

private:
    Context& context_;
    UniqueQueryPool pool_;
    double periodNs_ = 1.0;
    std::vector<std::string> scopes_;  // names of this recording's scopes, in order
    bool open_ = false;
    std::vector<PassTime> totals_;
};

}  // namespace huygens::vk
