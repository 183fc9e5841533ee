#version 450
layout(location = 0) in vec3 aPos;
layout(location = 2) in vec2 aTexCoords;
layout(location = 3) in vec4 aInstanceMatrix__c0;
layout(location = 4) in vec4 aInstanceMatrix__c1;
layout(location = 5) in vec4 aInstanceMatrix__c2;
layout(location = 6) in vec4 aInstanceMatrix__c3;
mat4 aInstanceMatrix;
layout(location = 0) out vec2 TexCoords;
layout(location = 1) flat out vec2 uvTransform__c0;
layout(location = 2) flat out vec2 uvTransform__c1;
layout(location = 3) flat out vec2 uvTransform__c2;
mat3x2 uvTransform;
layout(std140, set = 0, binding = 0) uniform Uniforms {
    mat4 projection;
    mat4 view;
};
void main()
{ aInstanceMatrix = mat4(aInstanceMatrix__c0, aInstanceMatrix__c1, aInstanceMatrix__c2, aInstanceMatrix__c3);
    TexCoords = aTexCoords;
    uvTransform = mat3x2(aInstanceMatrix[0].xy, aInstanceMatrix[1].xy, aInstanceMatrix[3].xy);
    gl_Position = projection * view * aInstanceMatrix * vec4(aPos, 1.0);
    uvTransform__c0 = uvTransform[0]; uvTransform__c1 = uvTransform[1]; uvTransform__c2 = uvTransform[2];
    // GL clip-space depth [-w, w] to [0, w]
    gl_Position.z = (gl_Position.z + gl_Position.w) * 0.5;
}
