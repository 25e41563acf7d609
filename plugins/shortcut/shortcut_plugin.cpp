#include "shortcut_shortener.h"
#include "varplan/plugin/plugin_api.h"

VARPLAN_REGISTER_PLUGINS(registrar) {
  registrar.addPathShortener(
      "shortcut",
      "certified straight shortcuts: greedy vertex reduction, random shortcuts along the path, "
      "vertex reduction again (OMPL PathSimplifier style); keeps the requested clearance",
      varplan::shortcut::shortcutParameters(),
      [] { return std::make_unique<varplan::shortcut::ShortcutShortener>(); });
}
