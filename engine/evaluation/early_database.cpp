#include "engine/evaluation/early_database.h"

#include <cstdio>
#include <set>
#include <sstream>

namespace s2d::evaluation {

database::Database early_database(const database::Database& finished, int group) {
    database::Database early;
    early.models = finished.models;
    early.meta = finished.meta;
    early.views = finished.views;
    for (size_t m = 0; m < early.models.size(); ++m)
        if (database::class_group(early.models[m].object_class) != group)
            for (database::PartWords& w : early.views->words[m]) w = {};
    return early;
}

EarlyDatabaseResult evaluate_early_databases(const retrieval::RetrievalIndex& finished, const AccuracyParams& params) {
    EarlyDatabaseResult out;
    out.finished = evaluate_accuracy(finished, params);
    std::set<int> groups;
    for (const database::Model& m : finished.db().models) groups.insert(database::class_group(m.object_class));
    for (int group : groups) {
        database::Database early = early_database(finished.db(), group);
        retrieval::RetrievalIndex index(early);
        AccuracyResult r = evaluate_accuracy(index, params);
        if (!r.rate.count(group)) continue;
        out.early.rate[group] = r.rate[group];
        out.early.scenarios[group] = r.scenarios[group];
    }
    return out;
}

std::string early_databases_markdown(const EarlyDatabaseResult& r, const AccuracyParams& p) {
    std::ostringstream out;
    out << accuracy_table_header(p);
    for (const auto& [group, rates] : r.early.rate) {
        out << "| " << database::class_group_name(group) << " | " << r.early.scenarios.at(group) << " |";
        for (auto l : p.lambdas) {
            char buf[40];
            std::snprintf(buf, sizeof buf, "%.2f / %.2f", rates.at(l), r.finished.rate.at(group).at(l));
            out << " " << buf << " |";
        }
        out << "\n";
    }
    return out.str();
}

}  // namespace s2d::evaluation
