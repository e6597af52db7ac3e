// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkhatchViewerKeys.h
 * @brief The viewer's keys: one table that the viewer dispatches on and that the help
 * overlay and `vtkhatch --help` print, so the three never disagree.
 *
 * Keys are X key symbols as VTK's interactors report them (vtkRenderWindowInteractor::
 * GetKeySym), so "plus" is the + key with or without shift, and F12 works like f3d's
 * screenshot key.
 */
#ifndef vtkhatchViewerKeys_h
#define vtkhatchViewerKeys_h

#include <string>
#include <vector>

enum class vtkhatchViewerAction
{
  Mode,        // stroke map <-> halftone
  Screen,      // halftone screen: line, dot, cross
  Coordinates, // where the strokes live: texture, screen, object
  Outline,     // silhouette and crease lines on/off
  Light,       // the key light fixed in the scene or following the camera
  Coarser,     // stroke scale up
  Finer,       // stroke scale down
  Screenshot,  // the drawing (without the overlay) into a PNG
  Help,        // the key list on/off
  Fit,         // the camera fitted to the model again
  Quit
};

struct vtkhatchViewerKey
{
  vtkhatchViewerAction Action;
  /// the key symbols that trigger it
  std::vector<std::string> KeySyms;
  /// how the help shows the keys, e.g. "+ -"
  const char* Shown;
  const char* What;
};

/// The table, in the order the help shows it.
const std::vector<vtkhatchViewerKey>& vtkhatchViewerKeyTable();

/// The action of a key symbol; false for a key the viewer does not use.
bool vtkhatchFindViewerAction(const std::string& keySym, vtkhatchViewerAction& action);

/// One line per key ("  m      stroke map / halftone"), each line starting with indent.
std::string vtkhatchViewerKeysHelp(const std::string& indent);

#endif
