# models/: see README.md
