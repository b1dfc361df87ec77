return { name = "badmanifest", version = "1", rules = {} }
