"""Legacy GLSL (1.10 / 1.20 with the compatibility built-ins) on glenv's core-profile context.

translate.py rewrites one shader stage into `#version 330 core`; builtins.py computes the
built-in uniforms (gl_ModelViewMatrix, gl_LightSource[]…) from glenv's State at a draw.
"""
from .translate import StageKey, Translation, TranslationError, translate

__all__ = ["StageKey", "Translation", "TranslationError", "translate"]
