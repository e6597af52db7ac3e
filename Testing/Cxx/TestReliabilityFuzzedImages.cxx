// SPDX-License-Identifier: BSD-3-Clause
// Fuzzed images for the style: a stroke map (vtkStrokeMapSource), a lightmap (a grey
// ramp) and a paper (vtkHatchingPaperSource) written as PNG files, then a fixed, seeded
// set of 19 broken variants of each - truncated (7 lengths), bit-flipped (1 to 64 flips,
// anywhere or in the first 64 bytes) and oversized or odd sizes (IHDR set to 8000x8000,
// 65535x1 and 0x0 with a valid CRC, 64 KiB of noise appended, the file doubled). VTK
// 9.1's vtkPNGReader crashes on files libpng stops reading (see PNGProblem), so each
// variant is first screened as an application on 9.1 must (chunk lengths and CRCs,
// IHDR, IEND, enough image data); the rest are read with vtkPNGReader. The image read
// (empty when screened out or rejected) is given to the style (SetStrokeMapData,
// SetLightmapImage, SetPaperImage) and drawn on a sphere in a 64x64 window. Checked for
// every case: no crash (ctest's timeout catches a hang), no GL error, hatching drawn
// (mean ink of the window between 0.02 and 0.9); where no image was read, the style
// says so (a warning or an error) and falls back. Also: more than a third are
// not read as an image.
#include "vtkHatchingPaperSource.h"
#include "vtkHatchingPolyDataMapper.h"
#include "vtkHatchingStyle.h"
#include "vtkHatchingTestGL.h"
#include "vtkHatchingTestUtilities.h"
#include "vtkStrokeMapSource.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkTestErrorObserver.h"
#include "vtkTestUtilities.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

using vtkHatchingTest::Check;
using vtkHatchingTest::Num;

namespace
{
using Bytes = std::vector<unsigned char>;

struct Random
{
  std::uint64_t State;
  std::uint64_t Next()
  {
    this->State = this->State * 6364136223846793005ull + 1442695040888963407ull;
    return this->State >> 17;
  }
  std::size_t Below(std::size_t n) { return n ? static_cast<std::size_t>(this->Next() % n) : 0; }
};

std::uint32_t Crc32(const unsigned char* data, std::size_t n)
{
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i)
  {
    c ^= data[i];
    for (int k = 0; k < 8; ++k)
    {
      c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
  }
  return c ^ 0xffffffffu;
}

void Put32(Bytes& b, std::size_t at, std::uint32_t v)
{
  b[at] = static_cast<unsigned char>(v >> 24);
  b[at + 1] = static_cast<unsigned char>(v >> 16);
  b[at + 2] = static_cast<unsigned char>(v >> 8);
  b[at + 3] = static_cast<unsigned char>(v);
}

// IHDR is the first chunk: length at 8, type at 12, width at 16, height at 20, CRC at 29
Bytes Resized(const Bytes& png, std::uint32_t width, std::uint32_t height)
{
  Bytes b = png;
  if (b.size() < 33)
  {
    return b;
  }
  Put32(b, 16, width);
  Put32(b, 20, height);
  Put32(b, 29, Crc32(b.data() + 12, 17));
  return b;
}

std::uint32_t Get32(const Bytes& b, std::size_t at)
{
  return (std::uint32_t(b[at]) << 24) | (std::uint32_t(b[at + 1]) << 16) |
    (std::uint32_t(b[at + 2]) << 8) | std::uint32_t(b[at + 3]);
}

// Why a PNG file would make VTK 9.1's vtkPNGReader crash, or an empty string. That
// reader crashes (in png_destroy_read_struct, after libpng reports the error) on any
// file libpng stops reading: cut short, a chunk's CRC wrong, an impossible header, or
// too little image data. So the file's structure is checked first, as an application
// on VTK 9.1 must: the signature, every chunk's length and CRC, IHDR first and sane,
// IEND, and at least as many IDAT bytes as zlib needs at its best ratio (1032:1).
std::string PNGProblem(const Bytes& b)
{
  static const unsigned char signature[8] = { 137, 80, 78, 71, 13, 10, 26, 10 };
  if (b.size() < 8 || !std::equal(signature, signature + 8, b.begin()))
  {
    return "no PNG signature";
  }
  std::size_t at = 8;
  std::uint64_t raw = 0;
  std::uint64_t idat = 0;
  bool first = true;
  while (at + 12 <= b.size())
  {
    const std::uint32_t length = Get32(b, at);
    const std::string type(b.begin() + at + 4, b.begin() + at + 8);
    if (length > b.size() - at - 12)
    {
      return "chunk " + type + " longer than the file";
    }
    if (Crc32(b.data() + at + 4, length + 4) != Get32(b, at + 8 + length))
    {
      return "chunk " + type + ": wrong CRC";
    }
    if (first)
    {
      if (type != "IHDR" || length != 13)
      {
        return "IHDR is not the first chunk";
      }
      const std::uint32_t w = Get32(b, at + 8);
      const std::uint32_t h = Get32(b, at + 12);
      const int depth = b[at + 16];
      const int colour = b[at + 17];
      const int channels = colour == 2 ? 3 : colour == 4 ? 2 : colour == 6 ? 4 : 1;
      if (w == 0 || h == 0 || w > 16384 || h > 16384 ||
        (depth != 1 && depth != 2 && depth != 4 && depth != 8 && depth != 16) ||
        (colour != 0 && colour != 2 && colour != 3 && colour != 4 && colour != 6))
      {
        return "impossible IHDR (" + std::to_string(w) + "x" + std::to_string(h) + ")";
      }
      raw = std::uint64_t(h) * (1 + (std::uint64_t(w) * channels * depth + 7) / 8);
      first = false;
    }
    if (type == "IDAT")
    {
      idat += length;
    }
    if (type == "IEND")
    {
      return idat * 1032 >= raw ? std::string() : "too little image data for its size";
    }
    at += 12 + length;
  }
  return "no IEND (cut short)";
}

Bytes Encode(vtkAlgorithmOutput* image)
{
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(image);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* result = writer->GetResult();
  return Bytes(result->GetPointer(0), result->GetPointer(0) + result->GetNumberOfValues());
}

struct Variant
{
  std::string Name;
  Bytes Data;
};

std::vector<Variant> Variants(const Bytes& in, Random& random)
{
  std::vector<Variant> v;
  const std::size_t n = in.size();
  for (double f : { 0.0, 0.01, 0.05, 0.2, 0.5, 0.8, 0.99 })
  {
    const std::size_t keep = std::min(n - 1, std::max<std::size_t>(1, f * n));
    v.push_back({ "truncated to " + std::to_string(keep), Bytes(in.begin(), in.begin() + keep) });
  }
  const struct
  {
    std::size_t Range;
    int Flips;
  } flips[] = { { n, 1 }, { n, 1 }, { n, 8 }, { n, 64 }, { 64, 1 }, { 64, 1 }, { 64, 4 } };
  for (const auto& f : flips)
  {
    Bytes b = in;
    for (int k = 0; k < f.Flips; ++k)
    {
      b[random.Below(std::min(f.Range, n))] ^= static_cast<unsigned char>(1u << random.Below(8));
    }
    v.push_back(
      { std::to_string(f.Flips) + " bits flipped in the first " + std::to_string(f.Range), b });
  }
  v.push_back({ "IHDR 8000x8000", Resized(in, 8000, 8000) });
  v.push_back({ "IHDR 65535x1", Resized(in, 65535, 1) });
  v.push_back({ "IHDR 0x0", Resized(in, 0, 0) });
  Bytes noise = in;
  for (int k = 0; k < 65536; ++k)
  {
    noise.push_back(static_cast<unsigned char>(random.Next()));
  }
  v.push_back({ "64 KiB of noise appended", noise });
  Bytes twice = in;
  twice.insert(twice.end(), in.begin(), in.end());
  v.push_back({ "doubled", twice });
  return v;
}
}

int TestReliabilityFuzzedImages(int argc, char* argv[])
{
  char* tempDir =
    vtkTestUtilities::GetArgOrEnvOrDefault("-T", argc, argv, "VTK_TEMP_DIR", "Testing/Temporary");
  const std::string dir = tempDir;
  delete[] tempDir;

  // the three images, valid
  vtkNew<vtkStrokeMapSource> strokes;
  strokes->SetSize(128);
  strokes->AddLayer(30.0, 7.0, 1.5, 0.6);
  strokes->AddLayer(-60.0, 9.0, 2.0, 0.6, 0.3);
  vtkNew<vtkHatchingPaperSource> paper;
  vtkNew<vtkImageData> ramp;
  ramp->SetDimensions(64, 64, 1);
  ramp->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  for (int y = 0; y < 64; ++y)
  {
    for (int x = 0; x < 64; ++x)
    {
      ramp->SetScalarComponentFromDouble(x, y, 0, 0, 4.0 * x);
    }
  }
  vtkNew<vtkTrivialProducer> rampProducer;
  rampProducer->SetOutput(ramp);
  const struct
  {
    const char* Name;
    Bytes Png;
  } images[] = { { "stroke map", Encode(strokes->GetOutputPort()) },
    { "lightmap", Encode(rampProducer->GetOutputPort()) },
    { "paper", Encode(paper->GetOutputPort()) } };

  bool ok = true;
  auto sphere = vtkHatchingTest::MakeSphere(32);
  vtkHatchingTest::Scene scene = vtkHatchingTest::MakeScene(sphere->GetOutputPort(), 64, 64);
  vtkHatchingStyle* style = scene.Mapper->GetStyle();
  vtkNew<vtkTest::ErrorObserver> drawing; // the style's and the mapper's messages
  style->AddObserver(vtkCommand::WarningEvent, drawing);
  style->AddObserver(vtkCommand::ErrorEvent, drawing);
  scene.Mapper->AddObserver(vtkCommand::WarningEvent, drawing);
  scene.Mapper->AddObserver(vtkCommand::ErrorEvent, drawing);
  scene.Window->Render();
  vtkHatchingTest::GLErrors(scene.Window);

  Random random{ 7 };
  const std::string file = dir + "/TestReliabilityFuzzedImages.png";
  int cases = 0;
  int readable = 0;
  int rejected = 0;
  int screened = 0;
  for (const auto& image : images)
  {
    for (const Variant& variant : Variants(image.Png, random))
    {
      ++cases;
      {
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(variant.Data.data()),
          static_cast<std::streamsize>(variant.Data.size()));
      }
      const std::string problem = PNGProblem(variant.Data);
      vtkNew<vtkTest::ErrorObserver> reading;
      vtkNew<vtkPNGReader> reader;
      reader->AddObserver(vtkCommand::WarningEvent, reading);
      reader->AddObserver(vtkCommand::ErrorEvent, reading);
      vtkImageData* read = reader->GetOutput();
      if (problem.empty())
      {
        reader->SetFileName(file.c_str());
        reader->Update();
      }
      else
      {
        // the application's message; the style then gets the empty image
        ++screened;
        reader->GetOutput()->Initialize();
      }
      const bool readFailed = !problem.empty() || reading->GetError() || reading->GetWarning() ||
        reader->GetErrorCode() != 0 || read->GetNumberOfPoints() == 0;
      vtkNew<vtkImageData> copy; // the reader's output outlives it in the style
      copy->DeepCopy(read);
      const std::string what = std::string(image.Name) + ", " + variant.Name;
      drawing->Clear();
      if (image.Name[0] == 's')
      {
        style->SetStrokeMapData(copy);
      }
      else if (image.Name[0] == 'l')
      {
        style->SetLightmapImage(copy);
      }
      else
      {
        style->SetPaperImage(copy);
      }
      scene.Window->Render();
      const int errors = vtkHatchingTest::GLErrors(scene.Window);
      const double ink = vtkHatchingTest::MeanInk(vtkHatchingTest::Capture(scene.Window));
      // the style says it got no usable image (its fallback: the default pattern, no
      // lightmap, flat paper)
      const bool said = drawing->GetError() || drawing->GetWarning();
      readable += readFailed ? 0 : 1;
      rejected += readFailed ? 1 : 0;
      std::ostringstream line;
      line << what << ": " << (readFailed ? "not read" : "read") << " (" << read->GetDimensions()[0]
           << "x" << read->GetDimensions()[1] << ", " << read->GetNumberOfScalarComponents()
           << " components)";
      if (!problem.empty() || reading->GetError() || reading->GetWarning())
      {
        line << ", reading: "
             << (!problem.empty() ? problem
                                  : (reading->GetErrorMessage() + reading->GetWarningMessage()))
                  .substr(0, 80);
      }
      if (said)
      {
        line << ", the style: "
             << (drawing->GetErrorMessage() + drawing->GetWarningMessage()).substr(0, 100);
      }
      line << "; ink " << ink << ", " << errors << " GL errors";
      const bool good = errors == 0 && ink > 0.02 && ink < 0.9 && (!readFailed || said);
      if (!good)
      {
        ok &= Check(false, line.str());
      }
      else
      {
        std::cout << line.str() << std::endl;
      }
      reading->Clear();
      drawing->Clear();
      style->SetStrokeMapData(nullptr);
      style->SetLightmapImage(nullptr);
      style->SetPaperImage(nullptr);
    }
  }
  std::remove(file.c_str());
  std::cout << cases << " cases: " << readable << " still read as an image, " << rejected
            << " not (" << screened << " by the structure check)" << std::endl;
  ok &= Check(cases == 3 * 19 && rejected > cases / 3,
    "every case ran, and more than a third were not read as an image (" + Num(rejected) + " of " +
      Num(cases) + ")");
  return ok ? 0 : 1;
}
