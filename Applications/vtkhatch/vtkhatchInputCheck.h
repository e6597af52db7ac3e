// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file  vtkhatchInputCheck.h
 * @brief Checks vtkhatch makes on a data file before and after a VTK reader reads it.
 *
 * Some of VTK's readers trust their input: VTK 9.1's vtkPLYReader reads as many
 * elements as the header announces whatever the file holds (a truncated or corrupted
 * file makes it read past its buffers and crash), and no reader checks that the point
 * ids of the cells it returns name existing points, which crashes the filters after it.
 * vtkhatch promises a message and exit status 1 for a bad file, so it checks what the
 * readers do not.
 */
#ifndef vtkhatchInputCheck_h
#define vtkhatchInputCheck_h

#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;
class vtkOutputWindow;

namespace vtkhatch
{
/**
 * Checks a PLY file as VTK 9.1's reader would read it: the header, then every element
 * it announces, value by value (binary: the bytes are there, list counts sane; text: a
 * line per element, numbers where numbers belong), and that faces name existing
 * vertices. Returns why the file cannot be read, or an empty string.
 */
std::string CheckPLY(const std::string& path);

/**
 * Checks what a reader returned: cell offsets in order, every cell's point ids name
 * existing points, known cell types with the number of points their type needs, and
 * attribute arrays as long as the points or cells they describe. Returns what is
 * wrong, or an empty string.
 */
std::string CheckCells(vtkDataObject* data);

/**
 * Checks the size an image reader announces (its whole extent, after
 * UpdateInformation): at most 2^31 points, so that no size computation overflows (VTK
 * 9.1's XML image reader crashes on an extent of 10^9 points a side). Returns what is
 * wrong, or an empty string; readers of other data pass.
 */
std::string CheckExtent(vtkAlgorithm* reader);

/**
 * Records the warnings and errors VTK prints while it exists (messages of objects no
 * observer watches, such as the reader vtkDataSetReader makes inside itself), and
 * prints them as before.
 */
class MessageRecorder
{
public:
  MessageRecorder();
  ~MessageRecorder();
  MessageRecorder(const MessageRecorder&) = delete;
  MessageRecorder& operator=(const MessageRecorder&) = delete;
  /// The first recorded message that says a read failed ("rror"), or an empty string.
  std::string ReadError() const;
  std::vector<std::string> Messages;

private:
  vtkOutputWindow* Previous;
  vtkOutputWindow* Window;
};
}

#endif
