#include "database/part_queue.h"

namespace s2d::database {

PartQueue::PartQueue(const std::vector<int>& group_of, std::function<int()> wanted, std::stop_token stop)
    : group_of_(group_of), wanted_(std::move(wanted)), stop_(std::move(stop)) {
    for (size_t i = 0; i < group_of_.size(); ++i) {
        waiting_[group_of_[i]].push_back(i);
        ++unfinished_[group_of_[i]];
    }
}

std::optional<size_t> PartQueue::next() {
    std::lock_guard lock(mutex_);
    if (stop_.stop_requested()) return std::nullopt;
    auto pick = waiting_.end();
    if (wanted_) pick = waiting_.find(wanted_());
    if (pick == waiting_.end()) {  // collection order: the group whose next item comes first
        for (auto it = waiting_.begin(); it != waiting_.end(); ++it)
            if (pick == waiting_.end() || it->second.front() < pick->second.front()) pick = it;
    }
    if (pick == waiting_.end()) return std::nullopt;
    size_t item = pick->second.front();
    pick->second.pop_front();
    if (pick->second.empty()) waiting_.erase(pick);
    return item;
}

int PartQueue::finish(size_t item) {
    std::lock_guard lock(mutex_);
    const int group = group_of_.at(item);
    return --unfinished_.at(group) == 0 ? group : -1;
}

}  // namespace s2d::database
