/**
 * @class   vtkObscuranceDirections
 * @brief   Icosphere directions: the vertices of a k-times subdivided icosahedron.
 *
 * The icosahedron's vertices (0,+-1,+-phi), (+-1,+-phi,0), (+-phi,0,+-1), normalised, are
 * subdivided k times by edge midpoints pushed back onto the unit sphere, giving
 * 10 * 4^k + 2 directions: 12, 42, 162, 642, 2562 for k = 0..4.  The set is centrally
 * symmetric; the directions are ordered so that direction 2j+1 is the opposite of
 * direction 2j, which lets a line sweep serve a direction and its opposite in one pass.
 *
 * Private to the module: it carries GLM types.
 */
#ifndef vtkObscuranceDirections_h
#define vtkObscuranceDirections_h

#include <glm/vec3.hpp>

#include <vector>

class vtkObscuranceDirections
{
public:
  /// True for 12, 42, 162, 642 and 2562.
  static bool IsValidCount(int count);

  /// Subdivision level k for a valid count, -1 otherwise.
  static int LevelForCount(int count);

  /**
   * Unit directions for a valid count (empty for an invalid one), in antipodal pairs:
   * result[2j+1] == -result[2j].
   */
  static std::vector<glm::dvec3> Generate(int count);
};

#endif
