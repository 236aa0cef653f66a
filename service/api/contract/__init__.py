"""The contract: request and response models, the rules JSON Schema cannot state, problem
documents, and the OpenAPI document built from them."""
