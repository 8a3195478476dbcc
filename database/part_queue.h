#pragma once
// The order in which the build describes parts, so that the class group someone is waiting
// for is ready first. Before each part it asks which group is wanted and takes that group's
// next part while it has one, else the next part in collection order; it says which group a
// finished part completes. A part's words do not depend on the order, so neither does the
// database.
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <stop_token>
#include <vector>

namespace s2d::database {

class PartQueue {
public:
    // group_of[i]: the class group of item i. `wanted` (may be empty) is asked before each
    // item, under the queue's lock: the group to take from (-1 or a finished group: none).
    PartQueue(const std::vector<int>& group_of, std::function<int()> wanted, std::stop_token stop);

    // The next item, or nullopt when every item is taken or a stop was asked. Thread-safe.
    std::optional<size_t> next();
    // Marks `item` finished; returns its group when it was that group's last item, else -1.
    int finish(size_t item);

private:
    std::mutex mutex_;
    std::vector<int> group_of_;
    std::function<int()> wanted_;
    std::stop_token stop_;
    std::map<int, std::deque<size_t>> waiting_;  // not yet taken, by group, in collection order
    std::map<int, size_t> unfinished_;           // taken or not, by group
};

}  // namespace s2d::database
