# DDS Security for runs across machines: the deployment's PKI and signed governance and
# permissions documents (OpenSSL's libcrypto), from the process roles of transport/.
find_package(OpenSSL REQUIRED)
add_library(skyroute_security pki.cc dds_documents.cc deployment.cc)
target_link_libraries(skyroute_security PUBLIC skyroute_transport PRIVATE OpenSSL::Crypto)
