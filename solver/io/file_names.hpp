// The names of the files the product writes and reads, in one place. A
// folder of one simulate run holds kResultFile and kHistoryFile; an optimize
// run kOptimizeFile; a paper study kStudyFile and, per structure, kCheckFile
// and kPictureFile; rendered frames live in kFramesDir beside kAnimationFile.
#pragma once

namespace tensegrity {

inline constexpr const char* kResultFile = "result.json";
inline constexpr const char* kHistoryFile = "history.csv";
inline constexpr const char* kOptimizeFile = "optimize.json";
inline constexpr const char* kCheckFile = "check.json";
inline constexpr const char* kStudyFileName = "study.json";
inline constexpr const char* kAnimationFileName = "animation.json";
inline constexpr const char* kPictureFile = "model.png";
inline constexpr const char* kFramesDir = "frames";
inline constexpr const char* kSpecFile = "spec.json";
// The evaluation store of an optimize or sweep folder (solver/store/).
inline constexpr const char* kStoreFile = "store.sqlite";
inline constexpr const char* kPlantComparisonDir = "linear_vs_structure";
// The paper study's sensitivity runs: <structure>/sensitivity/<parameter>/<value>/.
inline constexpr const char* kSensitivityDir = "sensitivity";
// The paper study's robust placement search of the tower (optimize.json).
inline constexpr const char* kRobustSearchDir = "robust_cvar0.9_4";
inline constexpr const char* kPlantComparisonFile = "comparison.json";

}  // namespace tensegrity
