// cairn ROC/AUC tools: curves, areas, uncertainty, thresholds, zones (seed 001 part a).
#pragma once
