# SPDX-FileCopyrightText: Copyright (c) 2026 the VTK Obscurance developers
# SPDX-License-Identifier: BSD-3-Clause
"""Private: the shader replacements and custom uniforms of obscurance shading.

The Python twin of Rendering/vtkObscuranceShaderReplacements.cxx.  It reads the GLSL
sections file (the one copy in the repository, or the one installed next to this module),
installs its pieces on a vtkShaderProperty with the same sections and custom uniforms as the
C++ class, takes them off again, and checks a generated ray-cast shader for each piece, so
that a VTK whose shader text changed is reported instead of rendering silently unshaded.
"""

import os

GLSL_FILE_NAME = "vtkObscuranceVolumeShadingFS.glsl"

# Uniform names; they must match vtkObscuranceVolumeShadingFS.glsl.
FIELD_TEXTURE_UNIFORM = "obsc_fieldTexture"
SPECTRAL_TEXTURE_UNIFORM = "obsc_spectralTexture"
MODE_UNIFORM = "obsc_mode"
LOW_UNIFORM = "obsc_low"
HIGH_UNIFORM = "obsc_high"
FIELD_SCALE_UNIFORM = "obsc_fieldScale"  # volume to obscurance texture coordinates
FIELD_SHIFT_UNIFORM = "obsc_fieldShift"
SALIENCY_MODE_UNIFORM = "obsc_saliencyMode"
SALIENCY_THRESHOLD_UNIFORM = "obsc_saliencyThreshold"
SALIENCY_GAIN_UNIFORM = "obsc_saliencyGain"

# The AmbientOnly replacements.  VTK 9.4 renamed the index of the ambient term
# (in_ambient[component] -> in_ambient[lightingComponent]); both variants are installed and
# whichever text the installed VTK generates is replaced.  Without shading (Shade off) the
# unlit colour is replaced instead, so the group needs one of the three to land.
AMBIENT_ONLY_REPLACEMENTS = (
    ("MatchAmbientTerm", "AmbientTerm"),
    ("MatchAmbientTerm94", "AmbientTerm94"),
    ("MatchUnlitColor", "UnlitColor"),
)


def find_glsl_file():
    """The GLSL sections file: next to this module (installed package data) or in the
    source checkout's Rendering/ folder; a clear error when neither exists."""
    here = os.path.dirname(os.path.abspath(__file__))
    candidates = [
        os.path.join(here, GLSL_FILE_NAME),
        os.path.normpath(os.path.join(here, "..", "..", "Rendering", GLSL_FILE_NAME)),
    ]
    for path in candidates:
        if os.path.isfile(path):
            return path
    raise FileNotFoundError(
        "obscurance shading needs %s; looked in: %s" % (GLSL_FILE_NAME, ", ".join(candidates))
    )


def parse_sections(text):
    """The named sections of the GLSL file: a line "//@@ Name" starts one, which runs to the
    next such line; trailing newlines and spaces are dropped (as the C++ parser does)."""
    sections = {}
    name = None
    body = []
    for line in text.split("\n"):
        if line.startswith("//@@ "):
            if name is not None:
                sections[name] = "\n".join(body).rstrip("\n ")
            name = line[5:].rstrip(" \r")
            body = []
        elif name is not None:
            body.append(line)
    if name is not None:
        sections[name] = "\n".join(body).rstrip("\n ")
    return sections


_SECTIONS = None


def sections():
    """The sections of the GLSL file, read once."""
    global _SECTIONS
    if _SECTIONS is None:
        with open(find_glsl_file(), encoding="utf-8") as f:
            _SECTIONS = parse_sections(f.read())
    return _SECTIONS


def fill(name, features):
    """Section `name` with each "//OBSC::Feature" line replaced by that feature's section,
    or removed when the feature is off (`features` maps a feature to on/off)."""
    text = sections().get(name, "")
    for feature in sorted(features):
        value = sections().get(feature, "") + "\n" if features[feature] else ""
        text = text.replace("//OBSC::" + feature + "\n", value)
    return text


def _landed(source, replacement):
    """True when `replacement` is in `source`.  VTK replaces its own //VTK:: tags after a
    pre-replacement, so each run of lines between tags is looked for on its own."""
    chunk = []
    chunks = []
    for line in replacement.split("\n"):
        if line.strip().startswith("//VTK::"):
            chunks.append(chunk)
            chunk = []
        else:
            chunk.append(line)
    chunks.append(chunk)
    return all("\n".join(c).strip() in source for c in chunks if "\n".join(c).strip())


class Features:
    """What enters the shader; anything else is a uniform."""

    __slots__ = ("spectral", "saliency", "ambient_only")

    def __init__(self, spectral=False, saliency=False, ambient_only=False):
        self.spectral = bool(spectral)
        self.saliency = bool(saliency)
        self.ambient_only = bool(ambient_only)

    def key(self):
        return (self.spectral, self.saliency, self.ambient_only)

    def __eq__(self, other):
        return isinstance(other, Features) and self.key() == other.key()

    def __ne__(self, other):
        return not self == other

    def __hash__(self):
        return hash(self.key())


class ShaderReplacements:
    """The replacements and uniforms installed on one shader property, and how to remove
    and check them."""

    def __init__(self):
        self._installed = False
        self._features = Features()
        self._property = None
        self._replacements = []  # (match section, replace first, replacement section text)
        self._uniforms = []

    def is_installed(self, prop=None, features=None):
        """True when installed (on `prop` with `features`, when given)."""
        if prop is None and features is None:
            return self._installed
        return self._installed and self._property is prop and self._features == features

    @property
    def shader_property(self):
        return self._property

    @property
    def features(self):
        return self._features

    def install(self, prop, features):
        """Adds the replacements and uniforms of `features` to `prop` (removing earlier ones)."""
        self.uninstall()
        s = sections()
        placeholders = {
            "Spectral": features.spectral,
            "SaliencyOpacity": features.saliency,
            "AmbientOnlyDeclarations": features.ambient_only,
            "AmbientOnlySetup": features.ambient_only,
            "ModulateAll": not features.ambient_only,
        }
        # (match section, replaceFirst, replacement, replaceAll).  Pre replacements
        # (replaceFirst) act on the template, post ones on the generated shader.
        replacements = [
            ("MatchLightingTag", True, fill("Declarations", placeholders), False),
            ("MatchLightingSignature", False, s["RenamedLightingSignature"], False),
            # Custom uniforms are declared as ints; a sampler is an int uniform in the API but
            # must be declared sampler3D in GLSL.
            ("MatchFieldSamplerDeclaration", False, s["FieldSamplerDeclaration"], False),
        ]
        if features.spectral:
            replacements.append(
                ("MatchSpectralSamplerDeclaration", False, s["SpectralSamplerDeclaration"], False)
            )
        if features.ambient_only:
            for match, replacement in AMBIENT_ONLY_REPLACEMENTS:
                replacements.append((match, False, s[replacement], True))
        for match, first, replacement, replace_all in replacements:
            prop.AddFragmentShaderReplacement(s[match], first, replacement, replace_all)
            self._replacements.append((match, first, replacement))

        uniforms = prop.GetFragmentCustomUniforms()

        def add(name, setter, value):
            getattr(uniforms, setter)(name, value)
            self._uniforms.append(name)

        add(FIELD_TEXTURE_UNIFORM, "SetUniformi", 0)
        add(FIELD_SCALE_UNIFORM, "SetUniform3f", [1.0, 1.0, 1.0])
        add(FIELD_SHIFT_UNIFORM, "SetUniform3f", [0.0, 0.0, 0.0])
        add(MODE_UNIFORM, "SetUniformi", 0)
        add(LOW_UNIFORM, "SetUniformf", 0.0)
        add(HIGH_UNIFORM, "SetUniformf", 0.0)
        if features.spectral:
            add(SPECTRAL_TEXTURE_UNIFORM, "SetUniformi", 0)
        if features.saliency:
            add(SALIENCY_MODE_UNIFORM, "SetUniformi", 0)
            add(SALIENCY_THRESHOLD_UNIFORM, "SetUniformf", 0.0)
            add(SALIENCY_GAIN_UNIFORM, "SetUniformf", 0.0)

        self._property = prop
        self._features = Features(features.spectral, features.saliency, features.ambient_only)
        self._installed = True

    def uninstall(self):
        """Removes everything install added; the property is as before."""
        if not self._installed:
            return
        prop = self._property
        if prop is not None:
            s = sections()
            for match, first, _ in self._replacements:
                prop.ClearFragmentShaderReplacement(s[match], first)
            uniforms = prop.GetFragmentCustomUniforms()
            for name in self._uniforms:
                uniforms.RemoveUniform(name)
        self._replacements = []
        self._uniforms = []
        self._property = None
        self._installed = False

    def check(self, source):
        """Checks the generated fragment shader `source` for the installed replacements.

        Returns (core, optional): the match sections whose replacement is missing.  A core
        miss means the obscurance is not applied at all (or the shader is broken); an
        optional miss (the AmbientOnly group, where none of its variants landed) means
        AmbientOnly has no effect.
        """
        core = []
        ambient = []
        ambient_landed = False
        ambient_names = {m for m, _ in AMBIENT_ONLY_REPLACEMENTS}
        for match, _, replacement in self._replacements:
            ok = _landed(source, replacement)
            if match in ambient_names:
                ambient.append(match)
                ambient_landed = ambient_landed or ok
            elif not ok:
                core.append(match)
        return core, ([] if ambient_landed else ambient)
