// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingRegionTable.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <algorithm>
#include <cmath>
#include <map>

vtkStandardNewMacro(vtkHatchingRegionTable);

namespace
{
const char* PatternNames[] = { "Blank", "Lines", "CrossHatch", "Dots", "Stipple", "StrokeMap",
  "Solid" };

// Eight patterns that stay apart in black and white: line directions differ by 45
// degrees or more, and the tones alternate lighter and darker; all are light enough
// (15-50% ink under full light) for the light to still shade a 3D surface.
struct Automatic
{
  int Pattern;
  double Angle;
  double Intensity;
};
const Automatic AutomaticCycle[8] = {
  { vtkHatchingRegionTable::Lines, 45.0, 0.7 },
  { vtkHatchingRegionTable::CrossHatch, 0.0, 0.6 },
  { vtkHatchingRegionTable::Dots, 0.0, 0.75 },
  { vtkHatchingRegionTable::Lines, -45.0, 0.65 },
  { vtkHatchingRegionTable::Stipple, 0.0, 0.8 },
  { vtkHatchingRegionTable::Lines, 0.0, 0.55 },
  { vtkHatchingRegionTable::CrossHatch, 45.0, 0.5 },
  { vtkHatchingRegionTable::Lines, 90.0, 0.85 },
};
}

//------------------------------------------------------------------------------
vtkHatchingRegionTable::vtkHatchingRegionTable() = default;
vtkHatchingRegionTable::~vtkHatchingRegionTable() = default;

//------------------------------------------------------------------------------
void vtkHatchingRegionTable::SetArrayName(const char* name)
{
  const std::string value = name ? name : "";
  if (value != this->ArrayName)
  {
    this->ArrayName = value;
    this->Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkHatchingRegionTable::CheckEntry(Entry& e)
{
  if (!std::isfinite(e.Value))
  {
    vtkErrorMacro("A region value must be finite, not " << e.Value << "; entry ignored.");
    return false;
  }
  if (e.Pattern < Blank || e.Pattern > Solid)
  {
    vtkWarningMacro("Region " << e.Value << ": unknown pattern " << e.Pattern << "; using Lines.");
    e.Pattern = Lines;
  }
  if (!std::isfinite(e.Angle))
  {
    vtkWarningMacro("Region " << e.Value << ": angle " << e.Angle << " is not finite; using 0.");
    e.Angle = 0.0;
  }
  if (!std::isfinite(e.Spacing) || e.Spacing <= 0.0)
  {
    vtkWarningMacro(
      "Region " << e.Value << ": spacing " << e.Spacing << " must be above 0; using 1.");
    e.Spacing = 1.0;
  }
  else if (e.Spacing < 0.01 || e.Spacing > 100.0)
  {
    const double clamped = std::min(100.0, std::max(0.01, e.Spacing));
    vtkWarningMacro("Region " << e.Value << ": spacing " << e.Spacing
                              << " is outside [0.01, 100]; using " << clamped << ".");
    e.Spacing = clamped;
  }
  if (!std::isfinite(e.Intensity) || e.Intensity < 0.0 || e.Intensity > 1.0)
  {
    const double clamped =
      std::isfinite(e.Intensity) ? std::min(1.0, std::max(0.0, e.Intensity)) : 0.5;
    vtkWarningMacro("Region " << e.Value << ": intensity " << e.Intensity
                              << " is outside [0, 1]; using " << clamped << ".");
    e.Intensity = clamped;
  }
  return true;
}

//------------------------------------------------------------------------------
void vtkHatchingRegionTable::SetRegion(
  double value, int pattern, double angle, double spacing, double intensity, const char* label)
{
  Entry e;
  e.Value = value;
  e.Pattern = pattern;
  e.Angle = angle;
  e.Spacing = spacing;
  e.Intensity = intensity;
  e.Label = label ? label : "";
  if (!this->CheckEntry(e))
  {
    return;
  }
  const int i = this->FindRegion(value);
  if (i >= 0)
  {
    this->Entries[static_cast<std::size_t>(i)] = e;
  }
  else
  {
    this->Entries.push_back(e);
  }
  this->Modified();
}

//------------------------------------------------------------------------------
void vtkHatchingRegionTable::RemoveRegion(double value)
{
  const int i = this->FindRegion(value);
  if (i >= 0)
  {
    this->Entries.erase(this->Entries.begin() + i);
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingRegionTable::RemoveAllRegions()
{
  if (!this->Entries.empty())
  {
    this->Entries.clear();
    this->Modified();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingRegionTable::SetDefaultRegion(
  int pattern, double angle, double spacing, double intensity)
{
  Entry e;
  e.Pattern = pattern;
  e.Angle = angle;
  e.Spacing = spacing;
  e.Intensity = intensity;
  this->CheckEntry(e);
  this->Default = e;
  this->Modified();
}

//------------------------------------------------------------------------------
int vtkHatchingRegionTable::FindRegion(double value) const
{
  for (std::size_t i = 0; i < this->Entries.size(); ++i)
  {
    if (this->Entries[i].Value == value)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

//------------------------------------------------------------------------------
int vtkHatchingRegionTable::FindRegionByLabel(const char* label) const
{
  if (!label)
  {
    return -1;
  }
  for (std::size_t i = 0; i < this->Entries.size(); ++i)
  {
    if (this->Entries[i].Label == label)
    {
      return static_cast<int>(i);
    }
  }
  return -1;
}

//------------------------------------------------------------------------------

double vtkHatchingRegionTable::GetRegionValue(int i) const
{
  return i >= 0 && i < this->GetNumberOfRegions() ? this->Entries[i].Value : 0.0;
}
int vtkHatchingRegionTable::GetRegionPattern(int i) const
{
  return i >= 0 && i < this->GetNumberOfRegions() ? this->Entries[i].Pattern : Blank;
}
double vtkHatchingRegionTable::GetRegionAngle(int i) const
{
  return i >= 0 && i < this->GetNumberOfRegions() ? this->Entries[i].Angle : 0.0;
}
double vtkHatchingRegionTable::GetRegionSpacing(int i) const
{
  return i >= 0 && i < this->GetNumberOfRegions() ? this->Entries[i].Spacing : 1.0;
}
double vtkHatchingRegionTable::GetRegionIntensity(int i) const
{
  return i >= 0 && i < this->GetNumberOfRegions() ? this->Entries[i].Intensity : 1.0;
}
const char* vtkHatchingRegionTable::GetRegionLabel(int i) const
{
  return i >= 0 && i < this->GetNumberOfRegions() ? this->Entries[i].Label.c_str() : "";
}

//------------------------------------------------------------------------------
void vtkHatchingRegionTable::Fill(
  const Entry& e, int& pattern, double& angle, double& spacing, double& intensity) const
{
  pattern = e.Pattern;
  angle = e.Angle;
  spacing = e.Spacing;
  intensity = e.Intensity;
}

//------------------------------------------------------------------------------
void vtkHatchingRegionTable::GetAutomaticRegion(
  double value, int& pattern, double& angle, double& spacing, double& intensity)
{
  const double v = std::isfinite(value) ? std::floor(value + 0.5) : 0.0;
  const long long k = static_cast<long long>(std::fmod(v, 8.0));
  const Automatic& a = AutomaticCycle[(k % 8 + 8) % 8];
  pattern = a.Pattern;
  angle = a.Angle;
  spacing = 1.0;
  intensity = a.Intensity;
}

//------------------------------------------------------------------------------
bool vtkHatchingRegionTable::LookUp(
  double value, int& pattern, double& angle, double& spacing, double& intensity) const
{
  const int i = this->FindRegion(value);
  if (i >= 0)
  {
    this->Fill(this->Entries[static_cast<std::size_t>(i)], pattern, angle, spacing, intensity);
    return true;
  }
  if (this->AutomaticDefaults)
  {
    GetAutomaticRegion(value, pattern, angle, spacing, intensity);
  }
  else
  {
    this->Fill(this->Default, pattern, angle, spacing, intensity);
  }
  return false;
}

//------------------------------------------------------------------------------
bool vtkHatchingRegionTable::LookUpLabel(const std::string& label, int order, int& pattern,
  double& angle, double& spacing, double& intensity) const
{
  const int i = this->FindRegionByLabel(label.c_str());
  if (i >= 0)
  {
    this->Fill(this->Entries[static_cast<std::size_t>(i)], pattern, angle, spacing, intensity);
    return true;
  }
  if (this->AutomaticDefaults)
  {
    GetAutomaticRegion(order, pattern, angle, spacing, intensity);
  }
  else
  {
    this->Fill(this->Default, pattern, angle, spacing, intensity);
  }
  return false;
}

//------------------------------------------------------------------------------
void vtkHatchingRegionTable::ComputeCellRegions(vtkPolyData* input, vtkAbstractArray* array,
  bool isCellArray, std::vector<double>& cellCategory, std::vector<std::string>& names)
{
  const vtkIdType numCells = input ? input->GetNumberOfCells() : 0;
  cellCategory.assign(static_cast<std::size_t>(numCells), 0.0);
  names.clear();
  if (!input || !array)
  {
    return;
  }
  // every tuple as a category: the value itself, or a string's rank among the strings
  vtkStringArray* strings = vtkStringArray::SafeDownCast(array);
  vtkDataArray* data = vtkDataArray::SafeDownCast(array);
  const vtkIdType numTuples = array->GetNumberOfTuples();
  std::vector<double> category(static_cast<std::size_t>(numTuples), 0.0);
  if (strings)
  {
    for (vtkIdType i = 0; i < numTuples; ++i)
    {
      names.push_back(strings->GetValue(i));
    }
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    for (vtkIdType i = 0; i < numTuples; ++i)
    {
      category[static_cast<std::size_t>(i)] = static_cast<double>(
        std::lower_bound(names.begin(), names.end(), strings->GetValue(i)) - names.begin());
    }
  }
  else if (data)
  {
    for (vtkIdType i = 0; i < numTuples; ++i)
    {
      category[static_cast<std::size_t>(i)] = data->GetComponent(i, 0);
    }
  }

  // the category of every cell: its own, or the one most of its points have
  cellCategory.assign(static_cast<std::size_t>(numCells), 0.0);
  if (isCellArray)
  {
    for (vtkIdType c = 0; c < numCells && c < numTuples; ++c)
    {
      cellCategory[static_cast<std::size_t>(c)] = category[static_cast<std::size_t>(c)];
    }
  }
  else
  {
    vtkCellArray* prims[4] = { input->GetVerts(), input->GetLines(), input->GetPolys(),
      input->GetStrips() };
    vtkIdType c = 0;
    std::map<double, int> votes;
    for (vtkCellArray* cells : prims)
    {
      auto it = vtk::TakeSmartPointer(cells->NewIterator());
      for (it->GoToFirstCell(); !it->IsDoneWithTraversal() && c < numCells; it->GoToNextCell(), ++c)
      {
        vtkIdType npts = 0;
        const vtkIdType* pts = nullptr;
        it->GetCurrentCell(npts, pts);
        votes.clear();
        for (vtkIdType k = 0; k < npts; ++k)
        {
          if (pts[k] >= 0 && pts[k] < numTuples)
          {
            ++votes[category[static_cast<std::size_t>(pts[k])]];
          }
        }
        double best = 0.0;
        int most = 0;
        for (const auto& vote : votes) // in increasing order: ties go to the smallest
        {
          if (vote.second > most)
          {
            most = vote.second;
            best = vote.first;
          }
        }
        cellCategory[static_cast<std::size_t>(c)] = best;
      }
    }
  }
}

//------------------------------------------------------------------------------
void vtkHatchingRegionTable::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ArrayName: " << this->ArrayName << "\n";
  os << indent << "AutomaticDefaults: " << (this->AutomaticDefaults ? "On" : "Off") << "\n";
  os << indent << "DefaultRegion: " << PatternNames[this->Default.Pattern] << " angle "
     << this->Default.Angle << " spacing " << this->Default.Spacing << " intensity "
     << this->Default.Intensity << "\n";
  for (const Entry& e : this->Entries)
  {
    os << indent << "Region " << e.Value << " (" << e.Label << "): " << PatternNames[e.Pattern]
       << " angle " << e.Angle << " spacing " << e.Spacing << " intensity " << e.Intensity << "\n";
  }
}
