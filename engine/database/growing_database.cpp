#include "engine/database/growing_database.h"

namespace s2d::database {
namespace {

class FinishedDatabase final : public GrowingDatabase {
public:
    explicit FinishedDatabase(Database db) : db_(std::make_shared<const Database>(std::move(db))) {
        status_.complete = true;
        for (const Model& m : db_->models) {
            status_.classes[m.object_class].parts += m.parts.size();
            status_.classes[m.object_class].described += m.parts.size();
        }
    }
    void prefer(ObjectClass) override {}
    std::shared_ptr<const Database> ready_for(ObjectClass) const override { return db_; }
    std::shared_ptr<const Database> wait_for(ObjectClass) override { return db_; }
    BuildStatus status() const override { return status_; }

private:
    std::shared_ptr<const Database> db_;
    BuildStatus status_;
};

}  // namespace

std::unique_ptr<GrowingDatabase> finished_database(Database db) {
    return std::make_unique<FinishedDatabase>(std::move(db));
}

std::string class_progress_text(const BuildStatus& status, ObjectClass c, bool usable) {
    std::string name = class_name(c);
    if (usable || status.complete) return name;
    auto it = status.classes.find(c);
    if (it == status.classes.end() || it->second.parts == 0) return name + " (waiting)";
    const ClassProgress& p = it->second;
    if (p.described == p.parts) return name + " 100% (its group is still building)";
    return name + " " + std::to_string(100 * p.described / p.parts) + "%";
}

}  // namespace s2d::database
