#pragma once
// A build that is used while it runs (the first run of the default database): it builds on a
// thread of its own, the class group someone waits for first, and each group is usable as soon
// as its parts have their words, through a database that holds every model and the words of
// the finished groups (the same models and words as the finished file; only the TF-IDF
// weights, counted over the drawings there so far, differ until it is complete). The file is
// written once, complete, by database::build; a stop (the destructor) keeps the finished
// parts in its resume folder, so the next run goes on from there.
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>

#include "database/build.h"
#include "engine/database/growing_database.h"

namespace s2d::database {

class ProgressiveBuild final : public GrowingDatabase {
public:
    // Starts at once; `first` is described first. `progress` (may be empty) gets the build's
    // stages as database::build reports them, from the build's thread.
    ProgressiveBuild(BuildRequest request, ObjectClass first, BuildProgress progress = {});
    ~ProgressiveBuild() override;  // asks the build to stop and waits for it (a few seconds at most)

    void prefer(ObjectClass c) override;
    std::shared_ptr<const Database> ready_for(ObjectClass c) const override;
    std::shared_ptr<const Database> wait_for(ObjectClass c) override;
    BuildStatus status() const override;
    // The finished database (its file written), waiting for it; throws the build's error.
    std::shared_ptr<const Database> wait_complete();

private:
    void run(std::stop_token stop);
    std::shared_ptr<const Database> ready_locked(ObjectClass c) const;

    BuildRequest request_;
    BuildProgress progress_;
    std::atomic<int> wanted_group_;
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    BuildStatus status_;
    std::vector<ObjectClass> class_of_model_;
    std::set<int> ready_groups_;
    std::shared_ptr<const Database> newest_;  // covers every group in ready_groups_
    bool ended_ = false;                      // run() has returned: complete, failed or stopped
    std::jthread thread_;                     // last: it starts once the rest is in place
};

}  // namespace s2d::database
