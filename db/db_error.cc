#include "db/db_error.h"

namespace vlpg {

const char* to_string(DbErrorCode code) {
  switch (code) {
    case DbErrorCode::kIo:
      return "kIo";
    case DbErrorCode::kConstraint:
      return "kConstraint";
    case DbErrorCode::kReadOnly:
      return "kReadOnly";
    case DbErrorCode::kWrongDim:
      return "kWrongDim";
    case DbErrorCode::kNonFinitePose:
      return "kNonFinitePose";
    case DbErrorCode::kNonFiniteEmbedding:
      return "kNonFiniteEmbedding";
    case DbErrorCode::kZeroEmbedding:
      return "kZeroEmbedding";
    case DbErrorCode::kEncoderMismatch:
      return "kEncoderMismatch";
    case DbErrorCode::kUnknownEncoder:
      return "kUnknownEncoder";
    case DbErrorCode::kUnknownSite:
      return "kUnknownSite";
    case DbErrorCode::kUnknownGraph:
      return "kUnknownGraph";
    case DbErrorCode::kUnknownNode:
      return "kUnknownNode";
    case DbErrorCode::kUnknownMission:
      return "kUnknownMission";
    case DbErrorCode::kUnknownExploration:
      return "kUnknownExploration";
    case DbErrorCode::kDuplicateNode:
      return "kDuplicateNode";
    case DbErrorCode::kInvalidMap:
      return "kInvalidMap";
    case DbErrorCode::kCorruptRow:
      return "kCorruptRow";
    case DbErrorCode::kSchemaTooNew:
      return "kSchemaTooNew";
  }
  return "unknown DbErrorCode";
}

DbError::DbError(DbErrorCode code, const std::string& message)
    : std::runtime_error(std::string(to_string(code)) + ": " + message), code_(code) {}

}  // namespace vlpg
