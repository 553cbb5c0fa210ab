name: outside
configurations:
  - {name: default, scenario: /etc/os-release}
  - {name: dir, scenario: ..}
