// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkhatchErrors.h
 * @brief Turns VTK's error and warning events into one clear line for vtkhatch.
 */
#ifndef vtkhatchErrors_h
#define vtkhatchErrors_h

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

namespace vtkhatch
{
// Collects the errors and warnings VTK raises on an algorithm and its executive, so
// that a bad file gives one clear message instead of VTK's error dump.
class ErrorCollector
{
public:
  ErrorCollector(const ErrorCollector&) = delete;
  ErrorCollector& operator=(const ErrorCollector&) = delete;
  void Watch(vtkAlgorithm* algorithm)
  {
    for (vtkObject* object :
      { static_cast<vtkObject*>(algorithm), static_cast<vtkObject*>(algorithm->GetExecutive()) })
    {
      object->AddObserver(vtkCommand::ErrorEvent, this->Command);
      object->AddObserver(vtkCommand::WarningEvent, this->Command);
    }
  }
  ErrorCollector()
  {
    this->Command->SetClientData(this);
    this->Command->SetCallback(
      [](vtkObject*, unsigned long event, void* client, void* data)
      {
        auto self = static_cast<ErrorCollector*>(client);
        std::string text = data ? static_cast<const char*>(data) : "";
        // VTK's messages start with the C++ source file and line, then the object's
        // class and address: keep the text after those
        const size_t cut = text.find("): ");
        if (cut != std::string::npos)
        {
          text = text.substr(cut + 3);
        }
        std::replace(text.begin(), text.end(), '\n', ' ');
        while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())))
        {
          text.pop_back();
        }
        (event == vtkCommand::ErrorEvent ? self->Errors : self->Warnings).push_back(text);
      });
  }
  std::vector<std::string> Errors;
  std::vector<std::string> Warnings;
  vtkNew<vtkCallbackCommand> Command;
};

/// The first non-empty message: what went wrong (the pipeline's echoes of it add nothing).
inline std::string Describe(const std::vector<std::string>& messages)
{
  // the first error says what went wrong; the pipeline's echoes of it add nothing
  for (const std::string& m : messages)
  {
    if (!m.empty())
    {
      return m;
    }
  }
  return std::string();
}

}

#endif
