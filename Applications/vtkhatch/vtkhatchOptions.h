// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkhatchOptions.h
 * @brief vtkhatch's command line: the options, their parsing, and its messages.
 *
 * Every setting of the drawing (style, tone, light, view, picture) and of the program
 * (a PNG to write, or the interactive viewer) is one field of vtkhatch::Options;
 * ParseArguments fills it from argv and says what is wrong with a bad command line.
 * Progress and Fail print vtkhatch's messages on stderr.
 */
#ifndef vtkhatchOptions_h
#define vtkhatchOptions_h

#include "vtkHatchingStyle.h"

#include <string>

namespace vtkhatch
{
enum ExitCode
{
  ExitOk = 0,
  ExitBadInput = 1,
  ExitUsage = 2,
  ExitRenderFailed = 3
};

struct Options
{
  std::string Input;
  std::string Output;
  int Mode = vtkHatchingStyle::StrokeMap;
  int Screen = vtkHatchingStyle::LineScreen;
  int Coordinates = -1; // auto
  double StrokeScale = 1.0;
  double Angle = 0.0;
  double Ink[3] = { 0.0, 0.0, 0.0 };
  double Paper[3] = { 1.0, 1.0, 1.0 };
  int Tone = -1; // light, or data-light when an array is given
  std::string ToneArray;
  bool Headlight = false;
  double Light[3] = { -1.0, 1.0, 1.0 };
  double Specular = 0.3;
  bool Outline = false;
  double OutlineWidth = 2.0;
  bool HasIso = false;
  double Iso = 0.0;
  int ViewAxis = 2; // look from +z
  int ViewSign = 1;
  double Azimuth = 0.0;
  double Elevation = 0.0;
  double Zoom = 1.0;
  int Size[2] = { 800, 800 };
  double Dpi = 96.0;
  /// open the viewer (no OUTPUT given, or --interactive); OUTPUT then names screenshots
  bool Interactive = false;
  /// replay these recorded events in the viewer, then quit (vtkInteractorEventRecorder)
  std::string PlayEvents;
};

/// Fills `o` from the command line; returns -1 to go on, or the exit code to end with.
int ParseArguments(int argc, char* argv[], Options& o);

/// A progress line on stderr, unless --quiet.
void Progress(const std::string& text);

/// An error line on stderr (with a pointer to --help for a bad command line); returns code.
int Fail(int code, const std::string& text);

std::string Lower(std::string s);
bool EndsWith(const std::string& s, const std::string& tail);
}

#endif
