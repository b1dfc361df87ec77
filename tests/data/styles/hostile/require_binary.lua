-- expect: binmod.lua: attempt to load a binary chunk
-- A module of the style's own folder that is a binary chunk is refused too.
require "lib.binmod"
