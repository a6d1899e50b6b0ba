// cairn I/O helpers shared by the tool and the examples: a strict numeric CSV reader and an SVG plot writer.
#pragma once
