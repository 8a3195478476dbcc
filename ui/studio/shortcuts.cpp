#include "ui/studio/shortcuts.h"

#include <map>
#include <stdexcept>

#include <GLFW/glfw3.h>

namespace s2d::studio {

std::optional<Shortcut> shortcut_for(int key, int mods) {
    const bool ctrl = (mods & GLFW_MOD_CONTROL) != 0, shift = (mods & GLFW_MOD_SHIFT) != 0;
    if (ctrl && key == GLFW_KEY_Z && !shift) return Shortcut{Command::Undo};
    if (ctrl && (key == GLFW_KEY_Y || (key == GLFW_KEY_Z && shift))) return Shortcut{Command::Redo};
    if (ctrl && key == GLFW_KEY_S) return Shortcut{Command::SaveSession};
    if (ctrl && key == GLFW_KEY_O) return Shortcut{Command::OpenSession};
    if (ctrl && key == GLFW_KEY_E) return Shortcut{Command::Export};
    if (key == GLFW_KEY_E) return Shortcut{Command::ToggleEraser};
    if (key == GLFW_KEY_C) return Shortcut{Command::ClearSketch};
    if (key == GLFW_KEY_F1) return Shortcut{Command::ToggleHelp};
    if (key == GLFW_KEY_ESCAPE) return Shortcut{Command::Quit};
    if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) return Shortcut{Command::ChooseEntry, size_t(key - GLFW_KEY_1)};
    return std::nullopt;
}

NamedKey key_named(const std::string& name) {
    std::string k = name;
    NamedKey out;
    if (k.rfind("ctrl+", 0) == 0) out.mods |= GLFW_MOD_CONTROL, k = k.substr(5);
    if (k.rfind("shift+", 0) == 0) out.mods |= GLFW_MOD_SHIFT, k = k.substr(6);
    if (k.size() == 1 && k[0] >= '1' && k[0] <= '9') {
        out.key = GLFW_KEY_1 + (k[0] - '1');
        return out;
    }
    static const std::map<std::string, int> keys = {{"z", GLFW_KEY_Z},   {"y", GLFW_KEY_Y},          {"s", GLFW_KEY_S},
                                                    {"e", GLFW_KEY_E},   {"c", GLFW_KEY_C},          {"o", GLFW_KEY_O},
                                                    {"f1", GLFW_KEY_F1}, {"escape", GLFW_KEY_ESCAPE}};
    const auto it = keys.find(k);
    if (it == keys.end()) throw std::runtime_error("unknown key '" + name + "'");
    out.key = it->second;
    return out;
}

const char* help_text() {
    return "Pick a class, then sketch a part over the grey reference drawing.\n"
           "The gallery fills with candidates as you draw; click one to place it.\n"
           "After a placement the gallery suggests parts to add next.\n\n"
           "Ctrl+Z undo          Ctrl+Y or Ctrl+Shift+Z redo\n"
           "E  eraser on/off     C  clear the sketch\n"
           "1-9  choose candidate or suggestion N\n"
           "Ctrl+S  save session Ctrl+O  open the saved session\n"
           "Ctrl+E  export glb/gltf/OBJ/PNG\n"
           "Drag the design to orbit (the canvas turns with it), wheel to zoom,\n"
           "right or middle drag to pan.\n"
           "F1  this help        Esc  quit";
}

}  // namespace s2d::studio
