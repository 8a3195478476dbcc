#!/usr/bin/env python3
"""Turns recorded design sessions (s2d design's session.json) into studio input scripts: the
same steps as mouse events in the studio's window (clicks on its widgets, strokes drawn on its
canvas, drags that orbit the view). Used to make ui/demos/studio-*.json from the headless
demos; the studio then designs the same objects by hand, so to speak.

    python3 ui/demos/make_studio_scripts.py SESSION.json OUT.json
"""
import json
import sys

ORBIT_DEGREES_PER_PIXEL = 0.4  # ui/studio/studio.cpp: dragging the design orbits 0.4 degrees a pixel
START_VIEW = (20.0, 15.0)      # the studio's first view (engine/session/session_state.h)


def convert(steps):
    events = [{"wait_frames": 3}]
    view = START_VIEW
    shots = 0
    for step in steps:
        op = step["op"]
        if op == "class":
            events.append({"click": "class:" + step["class"]})
        elif op == "view":
            dx = (step["azimuth"] - view[0]) / ORBIT_DEGREES_PER_PIXEL
            dy = (step["elevation"] - view[1]) / ORBIT_DEGREES_PER_PIXEL
            events.append({"drag_design": [dx, dy]})
            view = (step["azimuth"], step["elevation"])
        elif op == "label":
            events.append({"click": "label:" + step["label"]})
        elif op == "stroke":
            events.append({"draw": step["points"]})
        elif op == "lambda":
            continue  # the demos keep the default lambdas
        elif op == "choose":
            events.append({"wait": "gallery"})
            events.append({"screenshot": "%02d-candidates" % shots})
            shots += 1
            events.append({"click": "candidate:%d" % step["rank"]})
        elif op == "suggestion":
            events.append({"wait_frames": 3})
            events.append({"click": "suggestion:%d" % step["index"]})
        else:
            raise SystemExit("cannot turn step '%s' into mouse events" % op)
    events += [{"wait_frames": 5}, {"screenshot": "%02d-final" % shots}, {"click": "export"}, {"click": "save"}, {"quit": True}]
    return events


def main():
    if len(sys.argv) != 3:
        raise SystemExit(__doc__)
    session = json.load(open(sys.argv[1]))
    steps = session["steps"][: session.get("cursor", len(session["steps"]))]
    script = {"format": "s2d-studio-input", "version": 1,
              "comment": "Made by ui/demos/make_studio_scripts.py from " + sys.argv[1].split("/")[-2] + "'s session, for the default database.",
              "events": convert(steps)}
    with open(sys.argv[2], "w") as f:
        json.dump(script, f)
        f.write("\n")


if __name__ == "__main__":
    main()
