#ifndef VLPG_SERVER_API_ERROR_MAPPING_H_
#define VLPG_SERVER_API_ERROR_MAPPING_H_

#include "core/graph/graph_error.h"
#include "db/db_error.h"
#include "server/http/api_error.h"

namespace vlpg::server {

// The HTTP form of a refused graph operation: kUnknownNode 404, kDuplicateNode 409, the
// others (bad input) 422. 'field' names the request field at fault.
http::ApiError to_api_error(const GraphError& e, const std::string& field = "");
// The HTTP form of a storage failure: unknown ids 404, duplicates 409, refused values 422,
// I/O and other failures 503 (nothing was written, the request may be retried).
http::ApiError to_api_error(const DbError& e, const std::string& field = "");

}  // namespace vlpg::server

#endif  // VLPG_SERVER_API_ERROR_MAPPING_H_
