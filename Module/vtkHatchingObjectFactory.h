// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkHatchingObjectFactory
 * @brief   Opt-in override: every vtkPolyDataMapper::New() makes a hatching mapper.
 *
 * Existing applications create their mappers with vtkPolyDataMapper::New(). Calling
 * vtkHatchingObjectFactory::Install() makes those calls return
 * vtkHatchingPolyDataMapper objects that share one style (GetSharedStyle()), so a whole
 * application draws in ink without touching its pipeline code. The override is never
 * installed by itself: a process-wide override would hatch every actor, text and
 * widget geometry included, which a module must not do to an application that only
 * links it. Uninstall() restores VTK's own mapper for mappers created afterwards.
 *
 * @code
 * vtkHatchingObjectFactory::Install();
 * vtkHatchingObjectFactory::GetSharedStyle()->SetModeToHalftone();
 * vtkNew<vtkPolyDataMapper> mapper; // a vtkHatchingPolyDataMapper
 * @endcode
 *
 * @sa vtkHatchingPolyDataMapper
 */

#ifndef vtkHatchingObjectFactory_h
#define vtkHatchingObjectFactory_h

#include "vtkHatchingModule.h" // for export macro
#include "vtkObjectFactory.h"

class vtkHatchingStyle;

class VTKHATCHING_EXPORT vtkHatchingObjectFactory : public vtkObjectFactory
{
public:
  static vtkHatchingObjectFactory* New();
  vtkTypeMacro(vtkHatchingObjectFactory, vtkObjectFactory);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  const char* GetVTKSourceVersion() override;
  const char* GetDescription() override;

  /**
   * Register the factory (once) and make it the one that answers vtkPolyDataMapper.
   */
  static void Install();

  /**
   * Unregister the factory and re-enable the overrides it displaced.
   */
  static void Uninstall();

  /**
   * True while installed.
   */
  static bool IsInstalled();

  /**
   * The style shared by the mappers the factory creates.
   */
  static vtkHatchingStyle* GetSharedStyle();

protected:
  vtkHatchingObjectFactory();
  ~vtkHatchingObjectFactory() override = default;

private:
  vtkHatchingObjectFactory(const vtkHatchingObjectFactory&) = delete;
  void operator=(const vtkHatchingObjectFactory&) = delete;
};

#endif
