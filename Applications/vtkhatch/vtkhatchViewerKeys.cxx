// SPDX-License-Identifier: BSD-3-Clause
#include "vtkhatchViewerKeys.h"

#include <algorithm>
#include <sstream>

const std::vector<vtkhatchViewerKey>& vtkhatchViewerKeyTable()
{
  static const std::vector<vtkhatchViewerKey> table = {
    { vtkhatchViewerAction::Mode, { "m" }, "m", "style: stroke map / halftone" },
    { vtkhatchViewerAction::Screen, { "n" }, "n", "halftone screen: line, dot, cross" },
    { vtkhatchViewerAction::Coordinates, { "c" }, "c",
      "strokes on: the mesh's (texture coords or automatic), screen, object" },
    { vtkhatchViewerAction::Outline, { "o" }, "o", "outlines on / off" },
    { vtkhatchViewerAction::Light, { "l" }, "l", "light: follows the camera / fixed" },
    { vtkhatchViewerAction::Coarser, { "plus", "equal", "KP_Add" }, "+", "larger strokes" },
    { vtkhatchViewerAction::Finer, { "minus", "underscore", "KP_Subtract" }, "-",
      "smaller strokes" },
    { vtkhatchViewerAction::Screenshot, { "F12", "p" }, "F12 p", "screenshot (PNG)" },
    { vtkhatchViewerAction::Fit, { "r" }, "r", "fit the camera to the model" },
    { vtkhatchViewerAction::Help, { "h", "question" }, "h ?", "this help on / off" },
    { vtkhatchViewerAction::Quit, { "q", "Escape" }, "q Esc", "quit" },
  };
  return table;
}

bool vtkhatchFindViewerAction(const std::string& keySym, vtkhatchViewerAction& action)
{
  for (const vtkhatchViewerKey& key : vtkhatchViewerKeyTable())
  {
    if (std::find(key.KeySyms.begin(), key.KeySyms.end(), keySym) != key.KeySyms.end())
    {
      action = key.Action;
      return true;
    }
  }
  return false;
}

std::string vtkhatchViewerKeysHelp(const std::string& indent)
{
  std::ostringstream out;
  for (const vtkhatchViewerKey& key : vtkhatchViewerKeyTable())
  {
    std::string shown = key.Shown;
    shown.resize(std::max<size_t>(shown.size() + 1, 7), ' ');
    out << indent << shown << key.What << "\n";
  }
  return out.str();
}
