# Filled by the ui: .ts files compiled to .qm.
