#ifndef VLPG_DB_DB_ERROR_H_
#define VLPG_DB_DB_ERROR_H_

#include <stdexcept>
#include <string>

namespace vlpg {

// Why a storage operation was refused or failed. A refused write changes nothing.
enum class DbErrorCode {
  kIo,                  // SQLite could not open, read or write the file (or is busy).
  kConstraint,          // A schema constraint (CHECK, UNIQUE, FOREIGN KEY) rejected a row.
  kReadOnly,            // A write or checkpoint was attempted on a read-only connection.
  kWrongDim,            // Embedding length differs from the graph's or encoder's dim.
  kNonFinitePose,       // A pose component is NaN or infinite.
  kNonFiniteEmbedding,  // An embedding value is NaN or infinite.
  kZeroEmbedding,       // The embedding has zero norm (the pose graph could not load it).
  kEncoderMismatch,     // A graph is loaded with options naming another encoder.
  kUnknownEncoder,      // No encoder is registered under the given id.
  kUnknownSite,         // No site has the given id.
  kUnknownGraph,        // No graph has the given id.
  kUnknownNode,         // No node has the given id in the given graph.
  kDuplicateNode,       // A node with the given id already exists in the graph.
  kUnknownMission,      // No mission has the given id.
  kUnknownExploration,  // No exploration has the given id.
  kInvalidMap,          // A map's size, resolution, origin or cells are inconsistent.
  kCorruptRow,          // A stored row cannot be decoded (e.g. blob length != 4 * dim).
  kSchemaTooNew,        // The file's schema_version is newer than this code knows.
};

const char* to_string(DbErrorCode code);

// A typed storage failure whose message names the offending values.
class DbError : public std::runtime_error {
 public:
  DbError(DbErrorCode code, const std::string& message);
  DbErrorCode code() const { return code_; }

 private:
  DbErrorCode code_;
};

}  // namespace vlpg

#endif  // VLPG_DB_DB_ERROR_H_
