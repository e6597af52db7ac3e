// SPDX-License-Identifier: BSD-3-Clause
#include "vtkHatchingCellAttributes.h"

#include "vtkHatchingRegionTable.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTextureCache.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCellToVTKCellMap.h"
#include "vtkOpenGLError.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTextureObject.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

vtkStandardNewMacro(vtkHatchingCellAttributes);

namespace
{
constexpr int RegionSlots = vtkHatchingRegionTable::MaximumNumberOfRegions;

bool IsInteger(double v)
{
  return std::isfinite(v) && v == std::floor(v);
}
}

//------------------------------------------------------------------------------
vtkHatchingCellAttributes::vtkHatchingCellAttributes() = default;

//------------------------------------------------------------------------------
vtkHatchingCellAttributes::~vtkHatchingCellAttributes() = default;

//------------------------------------------------------------------------------
void vtkHatchingCellAttributes::Update(
  vtkPolyData* input, vtkDataArray* toneArray, vtkHatchingRegionTable* table)
{
  this->Table = table;
  this->CellTone = input && toneArray &&
    input->GetPointData()->GetAbstractArray(toneArray->GetName()) != toneArray;
  bool regionIsCell = false;
  vtkAbstractArray* regionArray = this->GetRegionArray(input, &regionIsCell);
  this->Regions = regionArray != nullptr;
  std::ostringstream state;
  if (this->CellTone)
  {
    state << "tone " << toneArray << " " << toneArray->GetMTime() << ";";
  }
  if (this->Regions)
  {
    state << "regions " << regionArray << " " << regionArray->GetMTime() << " " << regionIsCell
          << ";";
  }
  if (state.str() != this->State)
  {
    this->State = state.str();
    this->StateTime.Modified();
  }
}

//------------------------------------------------------------------------------
bool vtkHatchingCellAttributes::NeedsRebuild() const
{
  return (this->Regions || this->CellTone) && this->StateTime > this->BuildTime;
}

//------------------------------------------------------------------------------
vtkAbstractArray* vtkHatchingCellAttributes::GetRegionArray(vtkPolyData* input, bool* isCellArray)
{
  vtkHatchingRegionTable* table = this->Table;
  if (!table || !input)
  {
    return nullptr;
  }
  vtkObject* owner = this->Owner ? this->Owner : this;
  const std::string name = table->GetArrayName();
  vtkAbstractArray* cell = input->GetCellData()->GetAbstractArray(name.c_str());
  vtkAbstractArray* array = cell ? cell : input->GetPointData()->GetAbstractArray(name.c_str());
  if (isCellArray)
  {
    *isCellArray = cell != nullptr;
  }
  const vtkMTimeType checked = std::max(input->GetMTime(), array ? array->GetMTime() : 0);
  if (checked == this->CheckedTime && name == this->CheckedName)
  {
    return this->ArrayUsable ? array : nullptr;
  }
  this->CheckedTime = checked;
  this->CheckedName = name;
  this->ArrayUsable = false;
  const char* fallback = "; the style's pattern is drawn everywhere instead.";
  vtkDataArray* data = vtkDataArray::SafeDownCast(array);
  if (!array)
  {
    vtkErrorWithObjectMacro(
      owner, "The input has no cell or point array '" << name << "' for the regions" << fallback);
  }
  else if (vtkStringArray::SafeDownCast(array))
  {
    this->ArrayUsable = array->GetNumberOfComponents() == 1;
    if (!this->ArrayUsable)
    {
      vtkErrorWithObjectMacro(owner,
        "The region array '" << name << "' has " << array->GetNumberOfComponents()
                             << " components; region labels have one" << fallback);
    }
  }
  else if (!data)
  {
    vtkErrorWithObjectMacro(owner,
      "The region array '" << name << "' is neither numeric nor strings (" << array->GetClassName()
                           << ")" << fallback);
  }
  else if (data->GetNumberOfComponents() != 1)
  {
    vtkErrorWithObjectMacro(owner,
      "The region array '" << name << "' has " << data->GetNumberOfComponents()
                           << " components; region ids have one" << fallback);
  }
  else
  {
    const vtkIdType n = data->GetNumberOfTuples();
    vtkIdType bad = -1;
    for (vtkIdType i = 0; i < n && bad < 0; ++i)
    {
      if (!IsInteger(data->GetComponent(i, 0)))
      {
        bad = i;
      }
    }
    if (bad >= 0)
    {
      vtkErrorWithObjectMacro(owner,
        "The region array '" << name << "' is not integer valued (value "
                             << data->GetComponent(bad, 0) << " at tuple " << bad
                             << "): regions take integer ids or strings" << fallback);
    }
    else
    {
      this->ArrayUsable = true;
    }
  }
  return this->ArrayUsable ? array : nullptr;
}

//------------------------------------------------------------------------------
void vtkHatchingCellAttributes::ComputeRegionSlots(
  vtkPolyData* input, vtkAbstractArray* array, bool isCellArray, std::vector<float>& slots)
{
  const vtkIdType numCells = input->GetNumberOfCells();
  slots.assign(static_cast<std::size_t>(numCells), 0.0f);
  this->SlotValues.clear();
  this->SlotLabels.clear();

  // the region of every cell: a value, or a string's rank among the strings
  vtkStringArray* strings = vtkStringArray::SafeDownCast(array);
  std::vector<double> cellCategory;
  std::vector<std::string> names;
  vtkHatchingRegionTable::ComputeCellRegions(input, array, isCellArray, cellCategory, names);

  // a slot per distinct category, in increasing order; the last slot takes the values
  // past the maximum
  std::map<double, int> slotOf;
  for (double v : cellCategory)
  {
    slotOf.emplace(v, 0);
  }
  this->Overflow = static_cast<int>(slotOf.size()) > RegionSlots;
  if (this->Overflow)
  {
    vtkWarningWithObjectMacro(this->Owner ? this->Owner : this,
      "The region array '" << array->GetName() << "' has " << slotOf.size()
                           << " distinct values; the values past the first " << RegionSlots - 1
                           << " are drawn with the default "
                           << "region pattern.");
  }
  int next = 0;
  for (auto& item : slotOf)
  {
    item.second = std::min(next, RegionSlots - 1);
    if (next < RegionSlots)
    {
      this->SlotValues.push_back(item.first);
      this->SlotLabels.push_back(
        strings && item.first < names.size() ? names[static_cast<std::size_t>(item.first)] : "");
    }
    ++next;
  }
  for (vtkIdType c = 0; c < numCells; ++c)
  {
    slots[static_cast<std::size_t>(c)] =
      static_cast<float>(slotOf[cellCategory[static_cast<std::size_t>(c)]]);
  }
  if (!strings)
  {
    this->SlotLabels.clear();
  }
}

//------------------------------------------------------------------------------
void vtkHatchingCellAttributes::Build(vtkOpenGLRenderWindow* window, vtkPolyData* input,
  vtkHatchingStyle* style, vtkDataArray* toneArray, vtkOpenGLCellToVTKCellMap* cellMap,
  int representation)
{
  if (!input || !window || !(this->Regions || this->CellTone))
  {
    return;
  }
  const vtkIdType numCells = input->GetNumberOfCells();
  std::vector<float> tone(static_cast<std::size_t>(numCells), 1.0f);
  std::vector<float> slots(static_cast<std::size_t>(numCells), 0.0f);
  if (this->CellTone && toneArray)
  {
    std::vector<float> values;
    const vtkIdType nans = style->MapTone(toneArray, values);
    if (nans > 0)
    {
      vtkWarningWithObjectMacro(this->Owner ? this->Owner : this,
        "The tone array '" << toneArray->GetName() << "' has " << nans
                           << " NaN or infinite values; they are drawn as paper.");
    }
    std::copy_n(values.begin(), std::min(values.size(), tone.size()), tone.begin());
  }
  if (this->Regions)
  {
    bool isCell = false;
    vtkAbstractArray* regions = this->GetRegionArray(input, &isCell);
    if (regions)
    {
      this->ComputeRegionSlots(input, regions, isCell, slots);
    }
  }

  // one texel per OpenGL primitive, through the mapper's cell map
  vtkCellArray* prims[4] = { input->GetVerts(), input->GetLines(), input->GetPolys(),
    input->GetStrips() };
  cellMap->Update(prims, representation, input->GetPoints());
  const std::size_t numPrimitives = cellMap->GetSize();
  std::vector<float> texels(4 * std::max<std::size_t>(numPrimitives, 1), 0.0f);
  for (std::size_t i = 0; i < numPrimitives; ++i)
  {
    const vtkIdType cell = cellMap->GetValue(i);
    if (cell >= 0 && cell < numCells)
    {
      texels[4 * i + 0] = tone[static_cast<std::size_t>(cell)];
      texels[4 * i + 1] = slots[static_cast<std::size_t>(cell)];
    }
  }
  if (!this->Texture)
  {
    this->Texture = vtkSmartPointer<vtkTextureObject>::New();
    this->Buffer = vtkSmartPointer<vtkOpenGLBufferObject>::New();
    this->Buffer->SetType(vtkOpenGLBufferObject::TextureBuffer);
  }
  this->Texture->SetContext(window);
  this->Buffer->Upload(texels, vtkOpenGLBufferObject::TextureBuffer);
  this->Texture->CreateTextureBuffer(
    static_cast<unsigned int>(texels.size() / 4), 4, VTK_FLOAT, this->Buffer);
  vtkOpenGLCheckErrorMacro("failed after uploading the per-cell hatching attributes");
  ++this->UploadCount;
  this->BuildTime.Modified();
}

//------------------------------------------------------------------------------
bool vtkHatchingCellAttributes::Bind(vtkOpenGLRenderWindow* window)
{
  this->TextureBound = false;
  this->RegionScreensBound = false;
  if ((this->Regions || this->CellTone) && this->Texture)
  {
    this->Texture->Activate();
    this->TextureBound = true;
  }
  if (!this->Regions)
  {
    return false;
  }
  // the built-in screens, one texture for every mapper of the window
  vtkHatchingTextureCache* cache = vtkHatchingTextureCache::For(window);
  this->RegionScreens = cache ? cache->GetRegionScreens() : nullptr;
  if (this->RegionScreens)
  {
    this->RegionScreens->Activate();
    this->RegionScreensBound = true;
  }
  // the shader samples only the patterns the regions use: a table edit that brings in
  // another kind of pattern rebuilds it once (the buffer is built by now)
  const int patterns = this->ComputeRegionPatterns();
  const bool changed = patterns != this->RegionPatterns;
  this->RegionPatterns = patterns;
  return changed;
}

//------------------------------------------------------------------------------
void vtkHatchingCellAttributes::Unbind()
{
  if (this->TextureBound)
  {
    this->Texture->Deactivate();
    this->TextureBound = false;
  }
  if (this->RegionScreensBound)
  {
    this->RegionScreens->Deactivate();
    this->RegionScreensBound = false;
  }
}

//------------------------------------------------------------------------------
int vtkHatchingCellAttributes::GetCellDataUnit() const
{
  return this->TextureBound ? this->Texture->GetTextureUnit() : -1;
}

//------------------------------------------------------------------------------
int vtkHatchingCellAttributes::GetRegionScreensUnit() const
{
  return this->RegionScreensBound ? this->RegionScreens->GetTextureUnit() : -1;
}

//------------------------------------------------------------------------------
int vtkHatchingCellAttributes::GetNumberOfSlots() const
{
  return std::min<int>(RegionSlots, static_cast<int>(this->SlotValues.size()));
}

//------------------------------------------------------------------------------
void vtkHatchingCellAttributes::LookUpSlot(
  int slot, int& pattern, double& angle, double& spacing, double& intensity) const
{
  vtkHatchingRegionTable* table = this->Table;
  if (!table)
  {
    return;
  }
  if (this->Overflow && slot == RegionSlots - 1)
  {
    table->GetDefaultRegion(pattern, angle, spacing, intensity);
  }
  else if (!this->SlotLabels.empty())
  {
    table->LookUpLabel(
      this->SlotLabels[static_cast<std::size_t>(slot)], slot, pattern, angle, spacing, intensity);
  }
  else
  {
    table->LookUp(
      this->SlotValues[static_cast<std::size_t>(slot)], pattern, angle, spacing, intensity);
  }
}

//------------------------------------------------------------------------------
int vtkHatchingCellAttributes::ComputeRegionPatterns() const
{
  int patterns = 0;
  const int used = this->GetNumberOfSlots();
  for (int slot = 0; slot < used; ++slot)
  {
    int pattern = vtkHatchingRegionTable::Lines;
    double angle, spacing, intensity;
    this->LookUpSlot(slot, pattern, angle, spacing, intensity);
    patterns |= 1 << pattern;
  }
  return patterns;
}

//------------------------------------------------------------------------------
void vtkHatchingCellAttributes::ReleaseGraphicsResources(vtkWindow* window)
{
  // (released between draws: nothing is bound)
  this->TextureBound = false;
  this->RegionScreensBound = false;
  this->RegionScreens = nullptr;
  if (this->Texture)
  {
    this->Texture->ReleaseGraphicsResources(window);
  }
  if (this->Buffer)
  {
    this->Buffer->ReleaseGraphicsResources();
  }
  this->StateTime.Modified(); // rebuilt on the next draw
}

//------------------------------------------------------------------------------
void vtkHatchingCellAttributes::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CellTone: " << (this->CellTone ? "On" : "Off") << "\n";
  os << indent << "Regions: " << (this->Regions ? "On" : "Off") << "\n";
  os << indent << "Slots: " << this->GetNumberOfSlots() << "\n";
  os << indent << "UploadCount: " << this->UploadCount << "\n";
}
