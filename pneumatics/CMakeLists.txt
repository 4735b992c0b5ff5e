# pneumatics/: see README.md
