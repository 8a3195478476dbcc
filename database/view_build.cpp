#include "database/view_build.h"

#include <algorithm>
#include <cstring>
#include <mutex>
#include <optional>
#include <random>
#include <set>

#include "database/part_queue.h"
#include "database/stage_clock.h"
#include "engine/geometry/obb.h"
#include "engine/geometry/sampling.h"
#include "engine/index/vocabulary_file.h"
#include "engine/io/atomic_file.h"
#include "engine/io/byte_stream.h"
#include "engine/io/stopped.h"

namespace s2d::database {
namespace {

std::vector<uint8_t> encode_part_words(const PartWords& p) {
    io::ByteWriter w;
    w.u32(uint32_t(p.sketch.size()));
    for (const Words& v : p.sketch) w.array(v);
    for (const Words& v : p.style) w.array(v);
    for (const Words& v : p.detail) w.array(v);
    w.u64(io::checksum(w.bytes()));
    return w.bytes();
}

// The part's words from the work folder, or nullopt when absent or damaged (then redone).
std::optional<PartWords> load_part_words(const std::filesystem::path& file) {
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return std::nullopt;
    try {
        std::string data = io::read_file(file);
        if (data.size() < 8) return std::nullopt;
        std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(data.data()), data.size());
        uint64_t stored;
        std::memcpy(&stored, data.data() + data.size() - 8, 8);
        if (io::checksum(bytes.subspan(0, bytes.size() - 8)) != stored) return std::nullopt;
        io::ByteReader r(bytes.subspan(0, bytes.size() - 8), file.string());
        PartWords p;
        p.sketch.resize(r.u32("views"));
        for (Words& v : p.sketch) v = r.array<uint16_t>("sketch words");
        for (Words& v : p.style) v = r.array<uint16_t>("style words");
        for (Words& v : p.detail) v = r.array<uint16_t>("detail words");
        return p;
    } catch (const std::exception&) {
        return std::nullopt;
    }
}

void append(std::vector<float>& to, const features::GalfFeatures& f) {
    to.insert(to.end(), f.values.begin(), f.values.end());
}

}  // namespace

std::map<std::string, glm::vec3> common_views(const std::vector<Model>& models) {
    // The averaged shape of a category: the mean of its parts' second-moment matrices (parts
    // share the model frame, so they are aligned); its least-spread axis is the view that
    // shows the parts' outline best.
    std::map<std::string, glm::dmat3> moments;
    for (const Model& m : models)
        for (const Part& part : m.parts) {
            std::vector<glm::vec3> pts = geometry::sample_surface(part.mesh, 400, 7);
            glm::dvec3 mean(0.0);
            for (const glm::vec3& q : pts) mean += glm::dvec3(q);
            mean /= double(std::max<size_t>(pts.size(), 1));
            glm::dmat3 c(0.0);
            for (const glm::vec3& q : pts) c += glm::outerProduct(glm::dvec3(q) - mean, glm::dvec3(q) - mean);
            double trace = c[0][0] + c[1][1] + c[2][2];
            if (trace > 0.0) c /= trace;  // every part counts the same, whatever its size
            moments[part.label] += c;
        }
    std::map<std::string, glm::vec3> out;
    for (auto& [label, c] : moments) {
        glm::dvec3 values;
        glm::dmat3 vectors;
        geometry::symmetric_eigen(c, values, vectors);
        glm::vec3 axis = glm::normalize(glm::vec3(vectors[2]));
        // Point it toward the viewer's side of the model frame (+z, then +y, then +x first).
        if (axis.z < -1e-3f ||
            (std::abs(axis.z) <= 1e-3f && (axis.y < -1e-3f || (std::abs(axis.y) <= 1e-3f && axis.x < 0.0f))))
            axis = -axis;
        out[label] = axis;
    }
    return out;
}

namespace {

// Both halves of the build (pass 1 trains, pass 2 describes every part); `given` skips pass 1,
// `describe_parts` false stops after it.
ViewData run_view_build(const std::vector<Model>& models, const ViewBuildParams& params,
                        const std::filesystem::path& work_dir, const BuildProgress& progress, ViewBuildReport* report,
                        const ViewBuildBackends& backends, const ViewBuildSchedule& schedule, const ViewData* given,
                        bool describe_parts) {
    ViewBuildReport local;
    ViewBuildReport& rep = report ? *report : local;
    rep = {};
    if (given && !(given->params == params))
        throw std::invalid_argument("the vocabularies were trained with other drawing parameters than this build's");
    const bool keep = !work_dir.empty();
    if (keep) {
        std::filesystem::create_directories(work_dir);
        std::string print = std::to_string(drawing_fingerprint(models, params));
        // Words kept from a build with other vocabularies are no words of this one.
        if (given) print += " vocabularies " + std::to_string(io::checksum(encode_view_data(*given)));
        std::filesystem::path stamp = work_dir / "fingerprint";
        bool same = std::filesystem::exists(stamp) && io::read_file(stamp) == print;
        if (!same) {  // another build's leftovers: start this one afresh
            for (const auto& e : std::filesystem::directory_iterator(work_dir)) std::filesystem::remove_all(e.path());
            io::write_file_atomically(stamp, print);
        }
    }
    auto vocab_file = [&](int t) { return work_dir / ("vocabulary-" + std::to_string(t) + ".s2dv"); };
    auto part_file = [&](size_t m, size_t p) {
        return work_dir / ("part-" + std::to_string(m) + "-" + std::to_string(p) + ".words");
    };
    ViewData data;
    data.params = params;
    data.common_view = given ? given->common_view : common_views(models);
    // Given vocabularies were trained on a sample: every label here must have its common view
    // there (checked before the parallel loops, where an exception would end the process).
    for (const Model& m : models)
        for (const Part& part : m.parts)
            if (!data.common_view.count(part.label))
                throw std::runtime_error(
                    m.name + ": label '" + part.label + "' (" + class_name(m.object_class) +
                    ") has no common view in the vocabulary set: none of its sampled models has it; train the set "
                    "on a larger sample (s2d vocabularies --sample)");
    contours::ViewSphere sphere(params.views);
    features::Describer describer(params.describe, &data.vocabularies);
    const int dims = params.describe.galf.dims();

    std::vector<std::pair<size_t, size_t>> parts;  // (model, part)
    for (size_t m = 0; m < models.size(); ++m)
        for (size_t p = 0; p < models[m].parts.size(); ++p) parts.push_back({m, p});

    bool vocabularies_kept = keep;
    for (int t = 0; t < index::kTermCount && keep; ++t)
        vocabularies_kept = vocabularies_kept && std::filesystem::exists(vocab_file(t));
    if (given) {
        data.vocabularies = given->vocabularies;
        vocabularies_kept = true;
    } else if (vocabularies_kept) {
        for (int t = 0; t < index::kTermCount; ++t)
            data.vocabularies[size_t(t)] = index::read_vocabulary(vocab_file(t));
    }

    // Pass 1: features of a random subset of the parts, to train the three vocabularies.
    StageClock sampling_clock;
    std::vector<size_t> order(parts.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::mt19937_64 rng(params.seed);
    std::shuffle(order.begin(), order.end(), rng);
    std::array<std::vector<float>, index::kTermCount> samples;
    const size_t per_view = 1024 / 3;  // a rough count of features in a drawing, for the sample size
    size_t train_parts =
        std::clamp<size_t>(params.vocabulary_samples / (per_view * size_t(params.views)) + 1, 1, parts.size());
    if (vocabularies_kept) train_parts = 0;
    std::vector<features::PartDrawings> trained(train_parts);
    const std::string sampling = "drawing for the vocabularies";
    const size_t sampling_total = train_parts + (vocabularies_kept ? 0 : parts.size());
    if (progress && sampling_total) progress(sampling, 0, sampling_total);
#pragma omp parallel for schedule(dynamic)
    for (long long i = 0; i < (long long)train_parts; ++i) {
        auto [m, p] = parts[order[size_t(i)]];
        const Part& part = models[m].parts[p];
        trained[size_t(i)] = describer.draw_part(part.mesh, sphere.frames(), data.common_view.at(part.label));
    }

    // Where the feature stages run: measured on a dozen of the build's own drawings when asked
    // to choose (the assignment stage once the vocabularies exist).
    std::vector<features::LineImage> calibration;
    if (backends.context && backends.requested != gpu::Backend::Cpu && !parts.empty()) {
        const Part& first = models[parts[0].first].parts[parts[0].second];
        features::PartDrawings d =
            trained.empty() ? describer.draw_part(first.mesh, sphere.frames(), data.common_view.at(first.label))
                            : trained[0];
        calibration.assign(d.sphere.begin(), d.sphere.begin() + std::ptrdiff_t(std::min<size_t>(12, d.sphere.size())));
    }
    features::FeatureBackendChoice choice =
        calibration.empty()
            ? features::FeatureBackendChoice{}
            : features::choose_feature_backends(backends.requested, backends.context, calibration, index::Vocabulary{});
    auto device = std::make_unique<features::Describer>(params.describe, &data.vocabularies,
                                                        features::DescribeBackends{backends.context, choice});

    for (const features::PartDrawings& d : trained)
        for (const features::GalfFeatures& f : device->features(d.sphere))
            append(samples[size_t(index::Term::Sketch)], f);
    if (progress && train_parts) progress(sampling, train_parts, sampling_total);
    // The style and detail terms have two drawings a part: draw on every part for them, a
    // batch of parts at a time, in the parts' order.
    constexpr size_t kStyleBatch = 64;
    for (size_t start = 0; start < parts.size() && !vocabularies_kept; start += kStyleBatch) {
        throw_if_stopped(schedule.stop);
        const size_t end = std::min(parts.size(), start + kStyleBatch);
        std::vector<std::vector<features::LineImage>> common(end - start);
#pragma omp parallel for schedule(dynamic)
        for (long long i = (long long)start; i < (long long)end; ++i) {
            auto [m, p] = parts[size_t(i)];
            const Part& part = models[m].parts[p];
            glm::vec3 cv = data.common_view.at(part.label);
            common[size_t(i) - start] =
                describer.draw(part.mesh, {contours::view_frame(cv), contours::view_frame(-cv)});
        }
        std::vector<features::LineImage> styles, details;
        for (const auto& pair : common)
            for (const features::LineImage& n : pair) {
                styles.push_back(n);
                details.push_back(describer.detail_window(n));
            }
        std::vector<features::GalfFeatures> style_features = device->features(styles),
                                            detail_features = device->features(details);
        for (size_t k = 0; k < styles.size(); ++k) {
            append(samples[size_t(index::Term::Style)], style_features[k]);
            append(samples[size_t(index::Term::Detail)], detail_features[k]);
        }
        if (progress) progress(sampling, train_parts + end, sampling_total);
    }
    if (!vocabularies_kept) sampling_clock.record(rep.stage_seconds, "vocabulary_drawings");
    StageClock training_clock;
    for (int t = 0; t < index::kTermCount && !vocabularies_kept; ++t) {
        if (progress) progress("training vocabularies", size_t(t), index::kTermCount);
        std::vector<float>& s = samples[size_t(t)];
        size_t count = s.size() / size_t(dims);
        if (count > params.vocabulary_samples) {  // keep a random subset
            std::vector<float> kept;
            std::vector<size_t> pick(count);
            for (size_t i = 0; i < count; ++i) pick[i] = i;
            std::shuffle(pick.begin(), pick.end(), rng);
            for (size_t i = 0; i < params.vocabulary_samples; ++i)
                kept.insert(kept.end(), s.begin() + std::ptrdiff_t(pick[i] * dims),
                            s.begin() + std::ptrdiff_t((pick[i] + 1) * dims));
            s = std::move(kept);
            count = params.vocabulary_samples;
        }
        int words = int(std::min<size_t>(size_t(params.vocabulary_words), count));
        if (words < 1)
            throw std::runtime_error("no features to train vocabulary " + std::to_string(t) +
                                     " (are the parts' drawings empty?)");
        data.vocabularies[size_t(t)] = index::train_vocabulary(s, dims,
                                                               {.words = words,
                                                                .max_iterations = params.kmeans_iterations,
                                                                .seed = params.seed + uint64_t(t),
                                                                .stop = schedule.stop});
        ++rep.vocabularies_trained;
        if (keep) index::write_vocabulary(vocab_file(t), data.vocabularies[size_t(t)]);
    }
    if (progress) progress("training vocabularies", index::kTermCount, index::kTermCount);
    if (!vocabularies_kept) training_clock.record(rep.stage_seconds, "vocabulary_training");
    if (!calibration.empty()) {
        std::vector<float> values;
        for (const features::GalfFeatures& f : describer.features(calibration))
            values.insert(values.end(), f.values.begin(), f.values.end());
        choice.assign =
            features::choose_assign_backend(backends.requested, backends.context, values, calibration.size(),
                                            data.vocabularies[size_t(index::Term::Sketch)]);
        device = std::make_unique<features::Describer>(params.describe, &data.vocabularies,
                                                       features::DescribeBackends{backends.context, choice});
    }
    rep.backends = choice.summary();
    if (!describe_parts) return data;

    // Pass 2: every part's drawings, their features and words, the wanted class group first.
    StageClock words_clock;
    data.words.resize(models.size());
    for (size_t m = 0; m < models.size(); ++m) data.words[m].resize(models[m].parts.size());
    std::vector<int> group_of(parts.size());
    for (size_t i = 0; i < parts.size(); ++i) group_of[i] = class_group(models[parts[i].first].object_class);
    PartQueue queue(group_of, schedule.wanted_group, schedule.stop);
    std::mutex progress_mutex, snapshot_mutex;
    std::set<int> ready_groups;
    size_t done = 0;
    // Every part's work ends here, whether described or kept: the counts, the progress, and
    // the matching data so far once its group is complete.
    auto part_done = [&](size_t item, bool reused) {
        {
            std::lock_guard lock(progress_mutex);
            ++done;
            ++(reused ? rep.parts_reused : rep.parts_described);
            if (schedule.part_finished) schedule.part_finished(parts[item].first);
            if (progress) progress("drawing and describing every part", done, parts.size());
        }
        const int group = queue.finish(item);
        if (group < 0 || !schedule.group_ready) return;
        // The queue's lock orders every finished part's words before this copy; parts of
        // other groups, still being written, belong to other models and are not touched.
        std::lock_guard lock(snapshot_mutex);
        ready_groups.insert(group);
        ViewData so_far;
        so_far.params = data.params;
        so_far.common_view = data.common_view;
        so_far.vocabularies = data.vocabularies;
        so_far.words.resize(models.size());
        for (size_t m = 0; m < models.size(); ++m) {
            if (ready_groups.count(class_group(models[m].object_class)))
                so_far.words[m] = data.words[m];
            else
                so_far.words[m].resize(models[m].parts.size());
        }
        schedule.group_ready(group, so_far);
    };
    auto kept_words = [&](size_t m, size_t p) -> bool {
        if (!keep) return false;
        std::optional<PartWords> kept = load_part_words(part_file(m, p));
        if (!kept || kept->sketch.size() != size_t(params.views)) return false;
        data.words[m][p] = std::move(*kept);
        return true;
    };
    auto finish = [&](size_t m, size_t p, PartWords w) {
        if (keep) io::write_file_atomically(part_file(m, p), encode_part_words(w));
        data.words[m][p] = std::move(w);
    };
    if (!device->uses_gpu()) {
        // On the CPU: a part per thread.
#pragma omp parallel
        while (std::optional<size_t> item = queue.next()) {
            auto [m, p] = parts[*item];
            const Part& part = models[m].parts[p];
            bool reused = kept_words(m, p);
            if (!reused)
                finish(m, p, device->describe_part(part.mesh, sphere.frames(), data.common_view.at(part.label)));
            part_done(*item, reused);
        }
    } else {
        // With a stage on the device: a batch of parts drawn on every thread, then described
        // at once (a batch of 8 parts at 169 views is ~1,400 drawings, ~140 MB).
        constexpr size_t kPartBatch = 8;
        for (;;) {
            std::vector<size_t> todo;
            for (size_t k = 0; k < kPartBatch; ++k) {
                std::optional<size_t> item = queue.next();
                if (!item) break;
                if (kept_words(parts[*item].first, parts[*item].second))
                    part_done(*item, true);
                else
                    todo.push_back(*item);
            }
            if (todo.empty()) {
                if (schedule.stop.stop_requested() || done == parts.size()) break;
                continue;  // the whole batch was in the work folder
            }
            std::vector<features::PartDrawings> drawn(todo.size());
#pragma omp parallel for schedule(dynamic)
            for (long long k = 0; k < (long long)todo.size(); ++k) {
                auto [m, p] = parts[todo[size_t(k)]];
                const Part& part = models[m].parts[p];
                drawn[size_t(k)] = describer.draw_part(part.mesh, sphere.frames(), data.common_view.at(part.label));
            }
            std::vector<PartWords> words = device->describe_parts(drawn);
            for (size_t k = 0; k < todo.size(); ++k) {
                finish(parts[todo[k]].first, parts[todo[k]].second, std::move(words[k]));
                part_done(todo[k], false);
            }
        }
    }
    throw_if_stopped(schedule.stop);  // what was finished is in the work folder
    words_clock.record(rep.stage_seconds, "words");
    return data;
}

}  // namespace

ViewData build_view_data(const std::vector<Model>& models, const ViewBuildParams& params,
                         const std::filesystem::path& work_dir, const BuildProgress& progress, ViewBuildReport* report,
                         const ViewBuildBackends& backends, const ViewBuildSchedule& schedule,
                         const ViewData* trained) {
    return run_view_build(models, params, work_dir, progress, report, backends, schedule, trained, true);
}

ViewData train_vocabularies(const std::vector<Model>& models, const ViewBuildParams& params,
                            const BuildProgress& progress, ViewBuildReport* report, const ViewBuildBackends& backends,
                            std::stop_token stop) {
    return run_view_build(models, params, {}, progress, report, backends, ViewBuildSchedule{.stop = stop}, nullptr,
                          false);
}

}  // namespace s2d::database
