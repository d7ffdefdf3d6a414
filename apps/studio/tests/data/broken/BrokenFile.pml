{"id": 1, "name": "BrokenFile",, }
