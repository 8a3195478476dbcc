#include "database/progressive_build.h"

#include "engine/io/stopped.h"

namespace s2d::database {

ProgressiveBuild::ProgressiveBuild(BuildRequest request, ObjectClass first, BuildProgress progress)
    : request_(std::move(request)), progress_(std::move(progress)), wanted_group_(class_group(first)) {
    status_.stage = "starting";
    thread_ = std::jthread([this](std::stop_token stop) { run(std::move(stop)); });
}

ProgressiveBuild::~ProgressiveBuild() {
    thread_.request_stop();
    if (thread_.joinable()) thread_.join();
}

void ProgressiveBuild::prefer(ObjectClass c) { wanted_group_ = class_group(c); }

void ProgressiveBuild::run(std::stop_token stop) {
    BuildRequest request = request_;
    request.schedule.stop = stop;
    request.schedule.wanted_group = [this] { return wanted_group_.load(); };
    request.schedule.imported = [this](const std::vector<Model>& models) {
        std::lock_guard lock(mutex_);
        for (const Model& m : models) {
            class_of_model_.push_back(m.object_class);
            status_.classes[m.object_class].parts += m.parts.size();
        }
    };
    request.schedule.part_finished = [this](size_t model) {
        std::lock_guard lock(mutex_);
        ++status_.classes[class_of_model_.at(model)].described;
    };
    request.schedule.group_ready = [this](int group, std::shared_ptr<const Database> so_far) {
        {
            std::lock_guard lock(mutex_);
            ready_groups_.insert(group);
            newest_ = std::move(so_far);
        }
        changed_.notify_all();
    };
    BuildProgress progress = [this](const std::string& stage, size_t done, size_t total) {
        {
            std::lock_guard lock(mutex_);
            status_.stage = stage;
            status_.done = done;
            status_.total = total;
        }
        if (progress_) progress_(stage, done, total);
    };
    try {
        Database db = build(request, progress);
        std::lock_guard lock(mutex_);
        newest_ = std::make_shared<const Database>(std::move(db));
        status_.complete = true;
        status_.stage = "complete";
    } catch (const Stopped&) {
        std::lock_guard lock(mutex_);
        status_.stage = "stopped";
    } catch (const std::exception& e) {
        std::lock_guard lock(mutex_);
        status_.error = e.what();
    }
    {
        std::lock_guard lock(mutex_);
        ended_ = true;
    }
    changed_.notify_all();
}

std::shared_ptr<const Database> ProgressiveBuild::ready_locked(ObjectClass c) const {
    if (status_.complete || ready_groups_.count(class_group(c))) return newest_;
    return nullptr;
}

std::shared_ptr<const Database> ProgressiveBuild::ready_for(ObjectClass c) const {
    std::lock_guard lock(mutex_);
    return ready_locked(c);
}

std::shared_ptr<const Database> ProgressiveBuild::wait_for(ObjectClass c) {
    prefer(c);
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return ready_locked(c) || ended_; });
    if (auto db = ready_locked(c)) return db;
    throw std::runtime_error(status_.error.empty() ? "the build was stopped" : status_.error);
}

std::shared_ptr<const Database> ProgressiveBuild::wait_complete() {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return ended_; });
    if (status_.complete) return newest_;
    throw std::runtime_error(status_.error.empty() ? "the build was stopped" : status_.error);
}

BuildStatus ProgressiveBuild::status() const {
    std::lock_guard lock(mutex_);
    return status_;
}

}  // namespace s2d::database
