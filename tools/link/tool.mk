# tools/link: the host side of the binary protocol, compiled into each client
# (rotorctl, hhc, the protocol tests). Defined here, before tests/*/tests.mk
# are read, because their rules name these in prerequisites, which make
# expands as it reads them: a client test in a folder read before this
# definition would otherwise not be rebuilt when a protocol header changes.
PROTO_CLIENT_SRCS := tools/link/link.c firmware/proto/proto_codec.c
PROTO_CLIENT_DEPS := $(PROTO_CLIENT_SRCS) tools/link/link.h firmware/proto/proto_codec.h \
                     firmware/proto/proto.h firmware/proto/proto_wire.h
