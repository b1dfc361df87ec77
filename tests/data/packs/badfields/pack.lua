-- nurnie check: every bad field of a manifest, one line each.
-- check: unknown key 'rulez' in pack.lua (did you mean 'rules'?)
-- check: description: must be a string
-- check: name: says 'other', but the folder is 'badfields'
-- check: version: 'one' is not a version
-- check: engine: must be the oldest nurnie version
-- check: parts: must be the name of a folder inside the pack
-- check: styles[2]: must be the name of a file
-- check: styles: 'fine' is listed twice
-- check: styles: no file styles/fine.lua in the pack
return {
  name = "other",
  version = "one",
  description = 7,
  engine = "soon",
  rulez = {},
  parts = "../elsewhere",
  styles = { "fine", "not a name", "fine" },
}
-- problems: 9
