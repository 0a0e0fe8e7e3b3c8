# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""vtkObscuranceVolumeShading is wrapped: it imports with the system Python and its API
(enums, clamping, defaults) behaves as documented.  No rendering (no display needed)."""
import sys

import vtkobscurance
from vtkmodules.vtkRenderingCore import vtkVolume

s = vtkobscurance.vtkObscuranceVolumeShading()
errors = []


def check(condition, what):
    if not condition:
        errors.append(what)


check(s.GetMode() == s.Modulate, "default mode Modulate")
check(s.GetModeAsString() == "Modulate", "mode as string")
s.SetModeToSpectral()
check(s.GetMode() == vtkobscurance.vtkObscuranceVolumeShading.Spectral, "SetModeToSpectral")
s.SetModeToObscuranceOnly()
check(s.GetModeAsString() == "ObscuranceOnly", "ObscuranceOnly")
check((s.GetLow(), s.GetHigh()) == (0.0, 1.0), "default low/high")
s.SetLow(0.8)
s.SetHigh(0.5)
check((s.GetLow(), s.GetHigh()) == (0.8, 0.8), "High clamped to Low")
s.SetLowHigh(0.9, 0.3)
check((s.GetLow(), s.GetHigh()) == (0.3, 0.3), "SetLowHigh clamps Low to High")
s.SetLowHigh(-1.0, 2.0)
check((s.GetLow(), s.GetHigh()) == (0.0, 1.0), "SetLowHigh clamps to [0, 1]")
check(s.GetSaliencyOpacityMode() == s.NoSaliency, "default saliency mode")
check(abs(s.GetSaliencyThreshold() - 0.2) < 1e-12 and s.GetSaliencyGain() == 1.0,
      "saliency defaults")
s.SetSaliencyOpacityModeToThresholdGain()
check(s.GetSaliencyOpacityModeAsString() == "ThresholdGain", "ThresholdGain")
check(s.GetObscuranceArrayName() == "Obscurance", "array name")
check(s.GetInterpolationType() == 1, "linear by default")
check(s.GetEnabled() and not s.IsActive(), "enabled, not active before a frame")
v = vtkVolume()
s.SetVolume(v)
check(s.GetVolume() is v, "volume")

if errors:
    print("FAILED: " + "; ".join(errors))
    sys.exit(1)
print("ok")
