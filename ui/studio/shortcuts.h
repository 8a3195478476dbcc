#pragma once
// The studio's keyboard: which key does what, the names scripted input uses for keys
// ("ctrl+z", "3", "escape"), and the help panel's text, all from one table.
#include <optional>
#include <string>

namespace s2d::studio {

enum class Command {
    Undo,
    Redo,
    SaveSession,
    OpenSession,
    Export,
    ToggleEraser,
    ClearSketch,
    ToggleHelp,
    Quit,
    ChooseEntry
};

struct Shortcut {
    Command command;
    size_t entry = 0;  // ChooseEntry: the gallery entry, from 0
};

// The command a GLFW key with its modifiers gives, if any.
std::optional<Shortcut> shortcut_for(int glfw_key, int glfw_mods);

struct NamedKey {
    int key = 0, mods = 0;  // GLFW's
};
// "ctrl+shift+z" and the like; throws std::runtime_error for a name it does not know.
NamedKey key_named(const std::string& name);

// The help panel: the keys and the mouse, one line each.
const char* help_text();

}  // namespace s2d::studio
