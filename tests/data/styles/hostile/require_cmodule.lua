-- expect: module 'lib.cmod' not found in the script folders and rule packs
-- Only Lua source is found by require: a C module beside the style is not.
require "lib.cmod"
