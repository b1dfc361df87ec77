-- A manifest without a description: the run and nurnie check name the field.
-- check: description: must be a string
return { name = "badmanifest", version = "1", rules = {} }
-- problems: 1
