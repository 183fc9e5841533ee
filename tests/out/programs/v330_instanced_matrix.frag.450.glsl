#version 450
layout(location = 0) in vec2 TexCoords;
layout(location = 1) flat in vec2 uvTransform__c0;
layout(location = 2) flat in vec2 uvTransform__c1;
layout(location = 3) flat in vec2 uvTransform__c2;
mat3x2 uvTransform;
layout(location = 0) out vec4 FragColor;
void main()
{ uvTransform = mat3x2(uvTransform__c0, uvTransform__c1, uvTransform__c2);
    FragColor = vec4(uvTransform * vec3(TexCoords, 1.0), 0.0, 1.0);
}
