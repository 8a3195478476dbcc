#pragma once
// A database that may still be building. On a first run the default database becomes usable
// one class group at a time while the rest is drawn (database/progressive_build.h); the
// studio and `s2d design` read it through this interface, so they neither wait for all of it
// nor link the build.
#include <cstddef>
#include <map>
#include <memory>
#include <string>

#include "engine/database/store.h"

namespace s2d::database {

struct ClassProgress {
    size_t parts = 0;      // in the collection
    size_t described = 0;  // with their words
};

struct BuildStatus {
    std::string stage;                             // what the build is doing ("training vocabularies", ...)
    size_t done = 0, total = 0;                    // within that stage
    std::map<ObjectClass, ClassProgress> classes;  // empty until the collection is imported
    bool complete = false;
    std::string error;  // why the build failed; nothing more comes after one
};

class GrowingDatabase {
public:
    virtual ~GrowingDatabase() = default;
    // Describe c's class group next (it keeps its place once started).
    virtual void prefer(ObjectClass c) = 0;
    // The newest database whose matching data covers c's class group (a database still
    // building holds every model, and words for its finished groups: has_words); nullptr while
    // that group is drawn.
    virtual std::shared_ptr<const Database> ready_for(ObjectClass c) const = 0;
    // ready_for(c) once it is there, or the whole database when it is complete; throws
    // std::runtime_error with the build's error.
    virtual std::shared_ptr<const Database> wait_for(ObjectClass c) = 0;
    virtual BuildStatus status() const = 0;
};

// A finished database: ready for every class at once.
std::unique_ptr<GrowingDatabase> finished_database(Database db);

// "chair 40%" for a class still building, "chair" once it is usable (the studio's class list).
std::string class_progress_text(const BuildStatus& status, ObjectClass c, bool usable);

}  // namespace s2d::database
