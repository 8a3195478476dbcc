// The studio's strokes from pointer events (ui/studio/stroke_input): what arrives between two
// frames makes the same strokes as the same events spread over many frames; a press and a
// release inside one batch still make a stroke; presses off the canvas or under a window
// start none; points leaving the canvas are clamped to it; the eraser erases where pressed.
#include <gtest/gtest.h>

#include "ui/studio/stroke_input.h"

namespace s2d::studio {
namespace {

using Kind = PointerEvent::Kind;

std::vector<std::vector<glm::vec2>> finished(const std::vector<StrokeAction>& actions) {
    std::vector<std::vector<glm::vec2>> out;
    for (const StrokeAction& a : actions)
        if (a.kind == StrokeAction::Kind::Finished) out.push_back(a.points);
    return out;
}

std::vector<PointerEvent> strokes_events(int count, int points, glm::vec2 origin) {
    std::vector<PointerEvent> e;
    for (int s = 0; s < count; ++s) {
        glm::vec2 start = origin + glm::vec2(20.0f, 20.0f + 10.0f * float(s));
        e.push_back({Kind::Move, start});
        e.push_back({Kind::Press, start});
        for (int k = 1; k < points; ++k) e.push_back({Kind::Move, start + glm::vec2(3.0f * float(k), 0.0f)});
        e.push_back({Kind::Release, start + glm::vec2(3.0f * float(points - 1), 0.0f)});
    }
    return e;
}

TEST(StrokeInput, OneBatchMakesTheStrokesThatManyFramesMake) {
    const CanvasArea canvas{{100.0f, 50.0f}, 480.0f, true};
    std::vector<PointerEvent> events = strokes_events(20, 15, canvas.origin);
    StrokeInput at_once, one_by_one;
    auto all = finished(at_once.feed(events, canvas, false));  // every stroke inside one frame
    std::vector<std::vector<glm::vec2>> spread;
    for (const PointerEvent& e : events)
        for (auto& s : finished(one_by_one.feed({e}, canvas, false))) spread.push_back(s);
    ASSERT_EQ(all.size(), 20u);
    EXPECT_EQ(all, spread);
    for (const auto& s : all) {
        ASSERT_EQ(s.size(), 15u);
        EXPECT_EQ(s.front(), glm::vec2(20.0f, s.front().y));  // canvas pixels
    }
}

TEST(StrokeInput, PressesOffTheCanvasOrUnderAWindowStartNothingAndPointsAreClamped) {
    CanvasArea canvas{{0.0f, 0.0f}, 100.0f, true};
    StrokeInput in;
    EXPECT_TRUE(
        finished(
            in.feed({{Kind::Press, {150.0f, 10.0f}}, {Kind::Move, {20.0f, 20.0f}}, {Kind::Release, {30.0f, 30.0f}}},
                    canvas, false))
            .empty());
    canvas.accepts_press = false;
    EXPECT_TRUE(
        finished(in.feed({{Kind::Press, {10.0f, 10.0f}}, {Kind::Move, {20.0f, 20.0f}}, {Kind::Release, {30.0f, 30.0f}}},
                         canvas, false))
            .empty());
    canvas.accepts_press = true;
    auto s = finished(
        in.feed({{Kind::Press, {90.0f, 10.0f}}, {Kind::Move, {250.0f, 10.0f}}, {Kind::Release, {250.0f, -40.0f}}},
                canvas, false));
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0], (std::vector<glm::vec2>{{90.0f, 10.0f}, {99.0f, 10.0f}, {99.0f, 0.0f}}));
    // A press while a stroke is under way (a second button event) does not restart it.
    auto t = finished(in.feed({{Kind::Press, {10.0f, 10.0f}},
                               {Kind::Move, {20.0f, 10.0f}},
                               {Kind::Press, {50.0f, 50.0f}},
                               {Kind::Release, {30.0f, 10.0f}}},
                              canvas, false));
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].size(), 3u);
}

TEST(StrokeInput, TheEraserErasesWherePressed) {
    const CanvasArea canvas{{10.0f, 10.0f}, 100.0f, true};
    StrokeInput in;
    std::vector<StrokeAction> a = in.feed(
        {{Kind::Press, {40.0f, 50.0f}}, {Kind::Move, {60.0f, 50.0f}}, {Kind::Release, {60.0f, 50.0f}}}, canvas, true);
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(a[0].kind, StrokeAction::Kind::Erase);
    EXPECT_EQ(a[0].a, glm::vec2(30.0f, 40.0f));
    EXPECT_FALSE(in.drawing());
}

}  // namespace
}  // namespace s2d::studio
