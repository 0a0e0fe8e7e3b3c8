/**
 * @file   vtkObscuranceVTKCompatibility.h
 * @brief  Private: the differences between the VTK versions the rendering code is built
 *         against, in one place.
 *
 * The shader replacements match text of VTK's ray-cast shader; where a VTK release changed
 * that text, the matching section of vtkObscuranceVolumeShadingFS.glsl has a variant, and
 * this header says which one the VTK being built against needs.
 */
#ifndef vtkObscuranceVTKCompatibility_h
#define vtkObscuranceVTKCompatibility_h

#include "vtkVersionMacros.h"

/// VTK 9.4 renamed the lighting loop's index: `in_ambient[component]` (9.1 to 9.3) became
/// `in_ambient[lightingComponent]` (the sections MatchAmbientTerm94 / AmbientTerm94).
#if VTK_VERSION_NUMBER >= VTK_VERSION_CHECK(9, 4, 0)
#define OBSCURANCE_VTK_AMBIENT_TERM_SUFFIX "94"
#else
#define OBSCURANCE_VTK_AMBIENT_TERM_SUFFIX ""
#endif

#endif
// VTK-HeaderTest-Exclude: vtkObscuranceVTKCompatibility.h
