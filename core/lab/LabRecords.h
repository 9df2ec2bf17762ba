#pragma once
// Every record family of the lab's notebook, for code that handles them all (db/, the GUI).
#include "core/lab/GaugeRecords.h"
#include "core/lab/LabVocabulary.h"
#include "core/lab/RunRecords.h"
#include "core/lab/TestRecords.h"
