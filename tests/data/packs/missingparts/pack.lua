-- nurnie check: a pack whose parts folder and styles are not there.
-- check: parts: no folder 'parts' in the pack
-- check: styles: no file styles/ghost.lua in the pack
return {
  name = "missingparts",
  version = "0.1.0",
  description = "names a parts folder and a style it does not have",
  parts = "parts",
  styles = { "ghost" },
}
-- problems: 2
