# Lint configuration for ../../openapi.yaml (run by ./run.sh lint).
extends:
  - recommended
rules:
  # The project has not chosen a licence yet; add info.license when it does.
  info-license: off
  # components/responses/MethodNotAllowed (405) describes the answer to a
  # method that a path does not take, so no operation can reference it. The
  # contract test checks the server's 405 bodies against it.
  no-unused-components: off
