# validation/: see README.md
