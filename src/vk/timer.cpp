#include "vk/timer.hpp"

#include <algorithm>

#include "vk/check.hpp"
#include "vk/context.hpp"

namespace huygens::vk {

PassTimer::PassTimer(Context& context) : context_(context) {
    if (!context.timestampsSupported()) return;  // times read as absent, not as zero
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2 * kMaxScopes;
    VkQueryPool pool = VK_NULL_HANDLE;
    HUYGENS_VK(vkCreateQueryPool(context.device(), &info, nullptr, &pool));
    pool_ = UniqueQueryPool(context.device(), pool);
    periodNs_ = context.limits().timestampPeriod;
}

void PassTimer::reset(VkCommandBuffer commands) {
    scopes_.clear();
    open_ = false;
    if (enabled()) vkCmdResetQueryPool(commands, pool_, 0, 2 * kMaxScopes);
}

void PassTimer::begin(VkCommandBuffer commands, const std::string& pass) {
    if (!enabled()) return;
    if (open_) throw std::logic_error("timer scope '" + pass + "' opened inside another");
    if (scopes_.size() == kMaxScopes) throw std::logic_error("too many timer scopes in one submission");
    const auto index = static_cast<std::uint32_t>(scopes_.size());
    scopes_.push_back(pass);
    open_ = true;
    vkCmdWriteTimestamp(commands, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool_, 2 * index);
}

void PassTimer::end(VkCommandBuffer commands) {
    if (!enabled()) return;
    open_ = false;
    const auto index = static_cast<std::uint32_t>(scopes_.size() - 1);
    vkCmdWriteTimestamp(commands, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_, 2 * index + 1);
}

void PassTimer::collect() {
    if (!enabled() || scopes_.empty()) return;
    std::vector<std::uint64_t> stamps(2 * scopes_.size());
    HUYGENS_VK(vkGetQueryPoolResults(context_.device(), pool_, 0, static_cast<std::uint32_t>(stamps.size()),
                                     stamps.size() * sizeof(std::uint64_t), stamps.data(), sizeof(std::uint64_t),
                                     VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    for (std::size_t i = 0; i < scopes_.size(); ++i) {
        const double ms = static_cast<double>(stamps[2 * i + 1] - stamps[2 * i]) * periodNs_ * 1e-6;
        auto it = std::find_if(totals_.begin(), totals_.end(), [&](const PassTime& t) { return t.pass == scopes_[i]; });
        if (it == totals_.end()) it = totals_.insert(totals_.end(), PassTime{scopes_[i], 0.0, 0});
        it->milliseconds += ms;
        it->count += 1;
    }
    scopes_.clear();
}

}  // namespace huygens::vk
