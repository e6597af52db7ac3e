// SPDX-License-Identifier: BSD-3-Clause
#include "vtkhatchInputCheck.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellTypes.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVersionMacros.h" // VTK_VERSION_CHECK

// VTK 9.6 moved the cell type names to vtkCellTypeUtilities (vtkCellTypes' own is
// deprecated there) and lets an unstructured grid keep its cell types in any array
// (GetCellTypesArray deprecated for GetCellTypes)
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 6, 0)
#include "vtkCellTypeUtilities.h"
#endif

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

namespace
{
// records what VTK prints, then prints it as the window before it would
class vtkhatchRecordingWindow : public vtkOutputWindow
{
public:
  static vtkhatchRecordingWindow* New();
  vtkTypeMacro(vtkhatchRecordingWindow, vtkOutputWindow);
  void DisplayErrorText(const char* text) override
  {
    this->Record(text);
    this->Superclass::DisplayErrorText(text);
  }
  void DisplayWarningText(const char* text) override
  {
    this->Record(text);
    this->Superclass::DisplayWarningText(text);
  }
  std::vector<std::string>* Messages = nullptr;

private:
  void Record(const char* text)
  {
    if (this->Messages && text)
    {
      this->Messages->push_back(text);
    }
  }
};
vtkStandardNewMacro(vtkhatchRecordingWindow);

// bytes of a PLY scalar type, 0 if unknown
int PLYTypeSize(const std::string& type)
{
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8")
  {
    return 1;
  }
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16")
  {
    return 2;
  }
  if (type == "int" || type == "uint" || type == "int32" || type == "uint32" || type == "float" ||
    type == "float32")
  {
    return 4;
  }
  if (type == "double" || type == "float64")
  {
    return 8;
  }
  return 0;
}

std::string Num(double v)
{
  std::ostringstream o;
  o.precision(12);
  o << v;
  return o.str();
}

// offsets start at 0, never decrease and end at the connectivity's size; ids in range
std::string CheckCellArray(vtkCellArray* cells, vtkIdType points, const char* what)
{
  if (!cells || cells->GetNumberOfCells() == 0)
  {
    return std::string();
  }
  vtkDataArray* offsets = cells->GetOffsetsArray();
  vtkDataArray* connectivity = cells->GetConnectivityArray();
  const vtkIdType n = offsets->GetNumberOfTuples();
  const vtkIdType size = connectivity->GetNumberOfTuples();
  double previous = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double o = offsets->GetComponent(i, 0);
    if ((i == 0 && o != 0.0) || o < previous || o > size)
    {
      return std::string(what) + ": the cell offsets are broken (offset " + Num(o) + " of cell " +
        Num(i) + ", " + Num(size) + " point ids)";
    }
    previous = o;
  }
  if (previous != size)
  {
    return std::string(what) + ": the cell offsets end at " + Num(previous) + ", not at the " +
      Num(size) + " point ids";
  }
  for (vtkIdType i = 0; i < size; ++i)
  {
    const double id = connectivity->GetComponent(i, 0);
    if (!(id >= 0.0 && id < points))
    {
      return std::string(what) + ": a cell names point " + Num(id) + " of " + Num(points) +
        " points";
    }
  }
  return std::string();
}

// fixed point counts of the linear cell types, -1 for types of any count
int PointsOfType(int type)
{
  switch (type)
  {
    case VTK_VERTEX:
      return 1;
    case VTK_LINE:
      return 2;
    case VTK_TRIANGLE:
      return 3;
    case VTK_PIXEL:
    case VTK_QUAD:
    case VTK_TETRA:
      return 4;
    case VTK_PYRAMID:
      return 5;
    case VTK_WEDGE:
      return 6;
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
      return 8;
    case VTK_POLY_VERTEX:
    case VTK_POLY_LINE:
    case VTK_TRIANGLE_STRIP:
    case VTK_POLYGON:
      return -1;
    default:
    {
      // other types VTK knows (quadratic, higher order, polyhedra): any count
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 6, 0)
      const char* name = vtkCellTypeUtilities::GetClassNameFromTypeId(type);
#else
      const char* name = vtkCellTypes::GetClassNameFromTypeId(type);
#endif
      return std::string(name) == "UnknownClass" ? 0 : -1;
    }
  }
}
}

namespace vtkhatch
{
std::string CheckPLY(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
  {
    return "cannot open the file";
  }
  std::string line;
  if (!std::getline(in, line) || line.compare(0, 3, "ply") != 0)
  {
    return "the file does not start with `ply`";
  }
  struct Property
  {
    std::string Name;
    int Size = 0;      // the scalar, or a list's items
    int CountSize = 0; // a list's count; 0 for a scalar
    bool CountSigned = false;
    bool Integer = false;
    bool Signed = false;
  };
  struct Element
  {
    std::string Name;
    double Count = 0.0;
    std::vector<Property> Properties;
  };
  auto integer = [](const std::string& t)
  { return t != "float" && t != "float32" && t != "double" && t != "float64"; };
  auto isSigned = [](const std::string& t) { return t[0] != 'u'; };
  std::vector<Element> elements;
  std::string format;
  bool ended = false;
  int lines = 1;
  while (std::getline(in, line))
  {
    if (++lines > 10000 || in.tellg() > 1 << 20)
    {
      return "no end_header in the first megabyte";
    }
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    std::istringstream words(line);
    std::string word;
    words >> word;
    if (word == "end_header")
    {
      ended = true;
      break;
    }
    if (word == "format")
    {
      words >> format;
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
      {
        return "unknown format `" + format + "`";
      }
    }
    else if (word == "element")
    {
      Element e;
      std::string count;
      words >> e.Name >> count;
      char* end = nullptr;
      e.Count = std::strtod(count.c_str(), &end);
      if (count.empty() || *end || !(e.Count >= 0.0 && e.Count < 2147483647.0) ||
        e.Count != std::floor(e.Count))
      {
        return "element " + e.Name + " has no valid count (`" + count + "`)";
      }
      elements.push_back(e);
    }
    else if (word == "property")
    {
      if (elements.empty())
      {
        return "a property before any element";
      }
      Property p;
      std::string type;
      words >> type;
      if (type == "list")
      {
        std::string countType;
        words >> countType >> type;
        p.CountSize = PLYTypeSize(countType);
        p.CountSigned = isSigned(countType);
        if (!p.CountSize || !integer(countType))
        {
          return "a list property with a count of type `" + countType + "`";
        }
      }
      p.Size = PLYTypeSize(type);
      if (!p.Size)
      {
        return "a property of unknown type `" + type + "`";
      }
      p.Integer = integer(type);
      p.Signed = isSigned(type);
      words >> p.Name;
      elements.back().Properties.push_back(p);
    }
    else if (word != "comment" && word != "obj_info" && !word.empty())
    {
      return "an unknown header line `" + line.substr(0, 40) + "`";
    }
  }
  if (!ended)
  {
    return "the header has no end_header (the file is cut short)";
  }
  if (format.empty())
  {
    return "the header has no format line";
  }
  double vertices = 0.0;
  for (const Element& e : elements)
  {
    if (e.Name == "vertex")
    {
      vertices = e.Count;
      // the reader needs the coordinates (it crashes without them)
      for (const char* axis : { "x", "y", "z" })
      {
        bool found = false;
        for (const Property& p : e.Properties)
        {
          found |= p.Name == axis && !p.CountSize;
        }
        if (!found)
        {
          return std::string("the vertices have no property ") + axis;
        }
      }
    }
  }
  const std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (format == "ascii" && (body.empty() || body.back() != '\n'))
  {
    // VTK 9.1's reader frees a line twice when the file ends inside it
    return "the last line is cut short (the file does not end with a line break)";
  }
  const bool big = format == "binary_big_endian";
  std::size_t at = 0;
  std::istringstream text(format == "ascii" ? body : std::string());
  std::string textLine;
  for (const Element& e : elements)
  {
    const bool faces = e.Name == "face";
    for (double i = 0; i < e.Count; ++i)
    {
      std::istringstream tokens;
      if (format == "ascii")
      {
        do
        {
          if (!std::getline(text, textLine))
          {
            return "the header announces " + Num(e.Count) + " " + e.Name + " elements, the file " +
              "ends at number " + Num(i) + " (cut short?)";
          }
        } while (textLine.find_first_not_of(" \t\r") == std::string::npos);
        tokens.str(textLine);
      }
      for (const Property& p : e.Properties)
      {
        const bool indices = faces && (p.Name == "vertex_indices" || p.Name == "vertex_index");
        // read one value of `size` bytes (binary) or one token (text)
        auto value = [&](int size, bool isInteger, bool isSigned, double& v) -> bool
        {
          if (format == "ascii")
          {
            std::string token;
            if (!(tokens >> token))
            {
              return false;
            }
            char* end = nullptr;
            v = std::strtod(token.c_str(), &end);
            return !*end && (!isInteger || v == std::floor(v));
          }
          if (at + size > body.size())
          {
            return false;
          }
          std::uint64_t u = 0;
          for (int k = 0; k < size; ++k)
          {
            const unsigned char c = static_cast<unsigned char>(body[at + (big ? k : size - 1 - k)]);
            u = (u << 8) | c;
          }
          at += size;
          if (!isInteger)
          {
            v = 0.0; // floats: any bytes are a value
            return true;
          }
          if (isSigned && size < 8 && (u >> (8 * size - 1)))
          {
            v = static_cast<double>(static_cast<std::int64_t>(u) - (std::int64_t(1) << (8 * size)));
          }
          else
          {
            v = static_cast<double>(u);
          }
          return true;
        };
        double count = 1.0;
        if (p.CountSize && !value(p.CountSize, true, p.CountSigned, count))
        {
          return "element " + e.Name + " number " + Num(i) + ": its list is cut short";
        }
        if (!(count >= 0.0) || count > 1e6)
        {
          return "element " + e.Name + " number " + Num(i) + ": a list of " + Num(count) + " items";
        }
        if (format != "ascii" && !(indices && p.Integer))
        {
          // skip what need not be read
          if (at + count * p.Size > body.size())
          {
            return "element " + e.Name + " number " + Num(i) + " is cut short";
          }
          at += static_cast<std::size_t>(count) * p.Size;
          continue;
        }
        for (double k = 0; k < count; ++k)
        {
          double v = 0.0;
          if (!value(p.Size, p.Integer, p.Signed, v))
          {
            return "element " + e.Name + " number " + Num(i) + " is cut short or not a number";
          }
          if (indices && !(v >= 0.0 && v < vertices))
          {
            return "face " + Num(i) + " names vertex " + Num(v) + " of " + Num(vertices);
          }
        }
      }
    }
  }
  return std::string();
}

std::string CheckCells(vtkDataObject* data)
{
  vtkDataSet* set = vtkDataSet::SafeDownCast(data);
  if (!set)
  {
    return std::string();
  }
  const vtkIdType points = set->GetNumberOfPoints();
  const vtkIdType cells = set->GetNumberOfCells();
  // attribute arrays shorter than the points or cells they describe
  for (int k = 0; k < set->GetPointData()->GetNumberOfArrays(); ++k)
  {
    vtkAbstractArray* a = set->GetPointData()->GetAbstractArray(k);
    if (a && a->GetNumberOfTuples() < points)
    {
      return std::string("the point array '") + (a->GetName() ? a->GetName() : "") + "' has " +
        Num(a->GetNumberOfTuples()) + " values for " + Num(points) + " points";
    }
  }
  for (int k = 0; k < set->GetCellData()->GetNumberOfArrays(); ++k)
  {
    vtkAbstractArray* a = set->GetCellData()->GetAbstractArray(k);
    if (a && a->GetNumberOfTuples() < cells)
    {
      return std::string("the cell array '") + (a->GetName() ? a->GetName() : "") + "' has " +
        Num(a->GetNumberOfTuples()) + " values for " + Num(cells) + " cells";
    }
  }
  if (auto* poly = vtkPolyData::SafeDownCast(set))
  {
    const std::pair<vtkCellArray*, const char*> arrays[] = { { poly->GetVerts(), "vertices" },
      { poly->GetLines(), "lines" }, { poly->GetPolys(), "polygons" },
      { poly->GetStrips(), "triangle strips" } };
    for (const auto& a : arrays)
    {
      const std::string why = CheckCellArray(a.first, points, a.second);
      if (!why.empty())
      {
        return why;
      }
    }
  }
  else if (auto* grid = vtkUnstructuredGrid::SafeDownCast(set))
  {
    vtkCellArray* array = grid->GetCells();
    std::string why = CheckCellArray(array, points, "cells");
    if (!why.empty())
    {
      return why;
    }
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 6, 0)
    vtkDataArray* types = grid->GetCellTypes();
#else
    vtkDataArray* types = grid->GetCellTypesArray();
#endif
    const vtkIdType n = array ? array->GetNumberOfCells() : 0;
    if (n > 0 && (!types || types->GetNumberOfTuples() < n))
    {
      return "the cell types are missing for some of the " + Num(n) + " cells";
    }
    for (vtkIdType i = 0; i < n; ++i)
    {
      const int type = static_cast<int>(types->GetComponent(i, 0));
      const int wanted = PointsOfType(type);
      const vtkIdType size = array->GetCellSize(i);
      if (wanted == 0)
      {
        return "cell " + Num(i) + " has an unknown cell type (" + Num(type) + ")";
      }
      if ((wanted > 0 && size != wanted) || size < 1)
      {
        return "cell " + Num(i) + " of type " + Num(type) + " has " + Num(size) + " points";
      }
    }
  }
  return std::string();
}

std::string CheckExtent(vtkAlgorithm* reader)
{
  reader->UpdateInformation();
  vtkInformation* info = reader->GetOutputInformation(0);
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    return std::string();
  }
  int e[6];
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), e);
  double points = 1.0;
  for (int k = 0; k < 3; ++k)
  {
    points *= std::max(0.0, static_cast<double>(e[2 * k + 1]) - e[2 * k] + 1.0);
  }
  if (points > 2147483648.0)
  {
    std::ostringstream why;
    why << "its extent " << e[0] << ".." << e[1] << ", " << e[2] << ".." << e[3] << ", " << e[4]
        << ".." << e[5] << " is " << points << " points, more than vtkhatch reads (2^31)";
    return why.str();
  }
  return std::string();
}

MessageRecorder::MessageRecorder()
{
  this->Previous = vtkOutputWindow::GetInstance();
  this->Previous->Register(nullptr);
  auto* window = vtkhatchRecordingWindow::New();
  window->Messages = &this->Messages;
  this->Window = window;
  vtkOutputWindow::SetInstance(window);
}

MessageRecorder::~MessageRecorder()
{
  vtkOutputWindow::SetInstance(this->Previous);
  this->Previous->UnRegister(nullptr);
  this->Window->Delete();
}

std::string MessageRecorder::ReadError() const
{
  for (const std::string& m : this->Messages)
  {
    if (m.find("rror") != std::string::npos)
    {
      std::string text = m;
      const std::size_t cut = text.find("): ");
      if (cut != std::string::npos)
      {
        text = text.substr(cut + 3);
      }
      while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
      {
        text.pop_back();
      }
      return text;
    }
  }
  return std::string();
}
}
